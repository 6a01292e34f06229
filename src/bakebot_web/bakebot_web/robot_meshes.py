"""The meshes of `/robot_description`, for the browser's three.js view (pure Python, no rclpy).

A URDF names its meshes as `package://pkg/path`, `file:///abs/path` or a plain path; a browser can
fetch none of them. `MeshTable.from_urdf(text)` resolves each mesh named in the URDF to a local file
(ROS package dirs from AMENT_PREFIX_PATH, cmeel prefixes of the Python path such as
example-robot-data's, file URIs) and rewrites the URDF so that mesh *i* is `/api/mesh/<i>.<ext>`.
Only the files the URDF names can be served, by index: no path from the page reaches the disk.
"""
from __future__ import annotations

import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlsplit

MESH_TYPES = {'.stl': 'model/stl', '.dae': 'model/vnd.collada+xml', '.obj': 'model/obj'}
_FILENAME = re.compile(r'filename="([^"]+)"')


def _package_roots() -> list[Path]:
    roots = []
    for var in ('AMENT_PREFIX_PATH', 'CMAKE_PREFIX_PATH'):
        roots += [Path(p) / 'share' for p in os.environ.get(var, '').split(os.pathsep) if p]
    roots += [Path(p) / 'cmeel.prefix' / 'share' for p in sys.path if p]
    return roots


def resolve_mesh_uri(uri: str, roots: list[Path] | None = None) -> Path | None:
    """Local file of a URDF mesh name, or None when it is not found (or not a mesh type)."""
    if uri.startswith('package://'):
        rest = uri[len('package://'):]
        for root in roots if roots is not None else _package_roots():
            path = root / rest
            if path.is_file():
                break
        else:
            return None
    elif uri.startswith('file://'):
        path = Path(unquote(urlsplit(uri).path))
    else:
        path = Path(uri)
    if path.suffix.lower() not in MESH_TYPES or not path.is_file():
        return None
    return path


@dataclass
class MeshTable:
    """The URDF as the browser gets it, and the files behind its mesh URLs."""

    urdf: str
    files: list[Path] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)

    @classmethod
    def from_urdf(cls, text: str) -> 'MeshTable':
        """Resolve and number every mesh of the URDF (each file once)."""
        roots = _package_roots()
        index: dict[Path, int] = {}
        files: list[Path] = []
        missing: list[str] = []

        def sub(m: re.Match) -> str:
            path = resolve_mesh_uri(m.group(1), roots)
            if path is None:
                missing.append(m.group(1))
                return m.group(0)
            if path not in index:
                index[path] = len(files)
                files.append(path)
            return f'filename="/api/mesh/{index[path]}{path.suffix.lower()}"'
        return cls(_FILENAME.sub(sub, text), files, sorted(set(missing)))

    def mesh(self, name: str) -> tuple[str, bytes] | None:
        """(content type, bytes) of `<i>.<ext>`, or None when the URDF has no such mesh."""
        stem, dot, ext = name.partition('.')
        if not stem.isdigit() or not dot:
            return None
        i = int(stem)
        if i >= len(self.files) or self.files[i].suffix.lower() != '.' + ext.lower():
            return None
        return MESH_TYPES[self.files[i].suffix.lower()], self.files[i].read_bytes()
