"""The robot's meshes for the browser: URDF mesh names resolved and numbered, npm libraries served."""
import http.client

import pytest

from bakebot_web import app as app_module
from bakebot_web.robot_meshes import MeshTable, resolve_mesh_uri

pr2 = pytest.importorskip('pr2_sim_bridge.robot_model')


def test_pr2_meshes_resolve_and_only_they_are_served(tmp_path):
    urdf = pr2.pr2_urdf_path().read_text()
    table = MeshTable.from_urdf(urdf)
    assert not table.missing and len(table.files) > 20
    assert 'package://' not in table.urdf and 'filename="/api/mesh/0.stl"' in table.urdf
    ctype, data = table.mesh('0.stl')
    assert ctype == 'model/stl' and data == table.files[0].read_bytes()
    for bad in ('../0.stl', '0.dae', f'{len(table.files)}.stl', 'x.stl', '0'):
        assert table.mesh(bad) is None
    # file:// names (what the bridge publishes) and names that are no mesh
    f = tmp_path / 'part.stl'
    f.write_bytes(b'solid x\nendsolid x\n')
    t2 = MeshTable.from_urdf(f'<robot><link name="a"><visual><geometry><mesh filename="file://{f}"/>'
                             '</geometry></visual></link><link name="b"><visual><geometry>'
                             f'<mesh filename="{tmp_path}/nothing.stl"/></geometry></visual></link></robot>')
    assert t2.files == [f] and t2.missing == [f'{tmp_path}/nothing.stl']
    assert resolve_mesh_uri('package://no_such_pkg/a.stl') is None
    assert resolve_mesh_uri(str(tmp_path / 'notes.txt')) is None


class _Robot:
    def __init__(self):
        self.table = MeshTable.from_urdf(pr2.pr2_urdf_path().read_text())

    def robot_urdf(self):
        return self.table.urdf

    def robot_mesh(self, name):
        return self.table.mesh(name)


def test_routes_serve_urdf_meshes_and_only_the_vendored_libraries():
    if not (app_module.VENDOR_DIR / 'three' / 'build' / 'three.module.js').is_file():
        pytest.skip('npm libraries not installed (scripts/setup.sh runs npm ci in src/bakebot_web/web_vendor)')
    web = app_module.WebApp(_Robot(), app_module.WebConfig())
    status, ctype, body, _ = web.get('/api/robot.urdf')
    assert status == 200 and b'/api/mesh/0.stl' in body
    status, ctype, body, _ = web.get('/api/mesh/0.stl')
    assert status == 200 and ctype == 'model/stl' and len(body) > 100
    status, ctype, body, _ = web.get('/vendor/three/build/three.module.js')
    assert status == 200 and ctype == 'text/javascript' and b'WebGLRenderer' in body
    status, _, body, _ = web.get('/vendor/urdf-loader/src/URDFLoader.js')
    assert status == 200 and b'class URDFLoader' in body
    for bad in ('/vendor/three/package.json', '/vendor/three/build/../../urdf-loader/package.json',
                '/vendor/../package.json', '/api/mesh/../../etc/passwd'):
        assert web.get(bad)[0] == 404, bad
    # the page's import map is allowed by the CSP, nothing else inline
    assert "'sha256-" in app_module.CSP and 'unsafe-inline' not in app_module.CSP
