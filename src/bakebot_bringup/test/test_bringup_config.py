"""bringup.yaml, the launch file, the params files and the packages' entry points agree with each other."""
import ast
import re
from pathlib import Path

import pytest
import yaml

from bakebot_bringup import up
from bakebot_config import find_config

ROOT = Path(__file__).resolve().parents[3]
LAUNCH = ROOT / 'src' / 'bakebot_bringup' / 'launch' / 'bakebot.launch.py'


@pytest.fixture(scope='module')
def cfg():
    return up.load_config()


def _launch_nodes():
    tree = ast.parse(LAUNCH.read_text())
    nodes = []
    for call in ast.walk(tree):
        if isinstance(call, ast.Call) and getattr(call.func, 'id', None) == 'Node':
            kw = {k.arg: k.value.value for k in call.keywords if isinstance(k.value, ast.Constant)}
            nodes.append((kw['package'], kw['executable'], kw['name']))
    return nodes


def _console_scripts(package: str) -> set[str]:
    text = (ROOT / 'src' / package / 'setup.py').read_text()
    return set(re.findall(r"'([\w-]+) = [\w.]+:\w+'", text))


def test_launch_file_starts_the_same_nodes_as_bakebot_up(cfg):
    from_yaml = {(n['package'], n['executable'], n['name']) for n in cfg['nodes']}
    assert set(_launch_nodes()) == from_yaml


def test_every_node_has_an_entry_point_and_a_params_file_keyed_by_its_name(cfg):
    for node in cfg['nodes']:
        assert node['executable'] in _console_scripts(node['package']), node
        params = yaml.safe_load(find_config(node['package'], node['params_file']).read_text())
        assert node['name'] in params and 'ros__parameters' in params[node['name']], node['params_file']


def test_every_package_xml_is_format_3_and_names_its_folder():
    for xml in (ROOT / 'src').glob('*/package.xml'):
        text = xml.read_text()
        assert '<package format="3">' in text, xml
        assert f'<name>{xml.parent.name}</name>' in text, xml


def test_ready_servers_belong_to_configured_nodes(cfg):
    names = {n['name'] for n in cfg['nodes']}
    for server in cfg['ready']:
        assert server['node'] in names and server['kind'] in ('service', 'action'), server
        assert server['type'].startswith('bakebot_interfaces/'), server


def test_build_specs_applies_overrides(cfg, monkeypatch):
    monkeypatch.setattr(up, 'executable_path', lambda pkg, exe: [f'/bin/{exe}'])
    specs = {s.name: s for s in up.build_specs(cfg, gui=True, bag_dir='/tmp/b')}
    assert 'bakebot_web' not in specs  # optional: only with --web
    assert 'gui:=true' in specs['pr2_sim_bridge'].argv
    assert 'bag_dir:=/tmp/b' in specs['bakebot_recorder'].argv
    assert 'bag_dir:=/tmp/b' in specs['bakebot_executive'].argv
    assert specs['recipe_parser'].argv[:4] == ['/bin/recipe_parser', '--ros-args', '-r', '__node:=recipe_parser']
    no_rec = {s.name: s for s in up.build_specs(cfg, record=False, bag_dir='/tmp/b', options={'web'})}
    assert 'bakebot_recorder' not in no_rec and 'bakebot_web' in no_rec
    # nothing is recorded: the executive's last bag_dir is empty, so it names no bag
    assert [a for a in no_rec['bakebot_executive'].argv if a.startswith('bag_dir:=')][-1] == "bag_dir:=''"
    only = [s.name for s in up.build_specs(cfg, only=['akg_reasoner'])]
    assert only == ['akg_reasoner']


def test_exit_code_line_round_trips():
    codes = {'recipe_parser': 0, 'pr2_sim_bridge': -6, 'bakebot_web': None}
    line = '[bakebot-up] ' + up.format_exit_codes(codes)
    assert line == '[bakebot-up] exit codes: recipe_parser=0 pr2_sim_bridge=-6 bakebot_web=-'
    assert up.parse_exit_codes(line) == codes


def test_build_specs_gives_each_node_its_packages_params_file_or_the_override(cfg, monkeypatch, tmp_path):
    monkeypatch.setattr(up, 'executable_path', lambda pkg, exe: [f'/bin/{exe}'])
    monkeypatch.delenv('BAKEBOT_CONFIG_DIR', raising=False)

    def params_file(spec):
        return Path(spec.argv[spec.argv.index('--params-file') + 1])

    specs = {s.name: s for s in up.build_specs(cfg, options={'web'})}
    assert set(specs) == {n['name'] for n in cfg['nodes']}
    for node in cfg['nodes']:
        f = params_file(specs[node['name']])   # src/<package>/config/<file> (or share/<package>/config/<file>)
        assert (f.parent.parent.name, f.parent.name, f.name) == (node['package'], 'config', node['params_file'])
    (tmp_path / 'akg_reasoner.yaml').write_text('akg_reasoner:\n  ros__parameters: {}\n')
    specs = {s.name: s for s in up.build_specs(cfg, tmp_path, only=['akg_reasoner', 'recipe_parser'])}
    assert params_file(specs['akg_reasoner']) == tmp_path / 'akg_reasoner.yaml'
    assert params_file(specs['recipe_parser']).parent.parent.name == 'recipe_parser'   # not in tmp_path: its own
