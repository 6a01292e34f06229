"""Camera image conversion (duck-typed sensor_msgs/Image, no ROS)."""
import io
from types import SimpleNamespace

import pytest
from PIL import Image

from bakebot_web.images import image_to_png


def frame(encoding, w, h, step, data):
    return SimpleNamespace(encoding=encoding, width=w, height=h, step=step, data=data)


def test_bgr_with_row_padding_becomes_rgb_png():
    # 2x2 bgr8, rows padded to 8 bytes: pixel (0,0) pure blue in BGR order
    row0 = bytes([255, 0, 0, 0, 255, 0]) + b'\x00\x00'
    row1 = bytes([0, 0, 255, 10, 20, 30]) + b'\x00\x00'
    png = image_to_png(frame('bgr8', 2, 2, 8, row0 + row1))
    img = Image.open(io.BytesIO(png))
    assert img.size == (2, 2) and img.mode == 'RGB'
    assert img.getpixel((0, 0)) == (0, 0, 255) and img.getpixel((1, 1)) == (30, 20, 10)


def test_mono_and_errors():
    assert Image.open(io.BytesIO(image_to_png(frame('mono8', 3, 1, 3, b'\x00\x80\xff')))).getpixel((1, 0)) == 128
    with pytest.raises(ValueError, match='encoding'):
        image_to_png(frame('32FC1', 1, 1, 4, b'\x00' * 4))
    with pytest.raises(ValueError, match='size'):
        image_to_png(frame('rgb8', 4, 4, 12, b'\x00' * 10))
