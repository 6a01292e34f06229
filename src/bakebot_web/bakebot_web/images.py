"""sensor_msgs/Image to PNG for the camera view (duck-typed message, Pillow; no rclpy)."""
from __future__ import annotations

import io


def image_to_png(msg) -> bytes:
    """PNG bytes of a sensor_msgs/Image (rgb8, bgr8, rgba8, bgra8, mono8); ValueError otherwise."""
    from PIL import Image as PILImage
    modes = {'rgb8': ('RGB', 3), 'bgr8': ('RGB', 3), 'rgba8': ('RGBA', 4), 'bgra8': ('RGBA', 4), 'mono8': ('L', 1)}
    if msg.encoding not in modes:
        raise ValueError(f'unsupported image encoding {msg.encoding!r}')
    mode, channels = modes[msg.encoding]
    w, h, step = int(msg.width), int(msg.height), int(msg.step)
    data = bytes(msg.data)
    if w <= 0 or h <= 0 or step < w * channels or len(data) < step * h:
        raise ValueError('image size does not match its data')
    rows = b''.join(data[r * step:r * step + w * channels] for r in range(h))
    img = PILImage.frombytes(mode, (w, h), rows)
    if msg.encoding in ('bgr8', 'bgra8'):
        bands = img.split()
        img = PILImage.merge(mode, (bands[2], bands[1], bands[0]) + tuple(bands[3:]))
    out = io.BytesIO()
    img.save(out, format='PNG')
    return out.getvalue()
