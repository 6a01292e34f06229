"""Every package's params file (src/<package>/config/<node>.yaml) agrees with the defaults in code: the config
dataclasses and the nodes' own tables.

A parameter has its default in one place in code (a dataclass field, or a node's parameter table built from the
dataclasses); the YAML repeats it for people to read and edit. These tests fail when the two drift apart, and when a
YAML key is unknown to the code. No ROS graph is started (the node modules are imported, not run).
"""
from dataclasses import asdict, fields, is_dataclass
import pytest
import yaml
from bakebot_config import find_config

PACKAGE = {'bakebot_recorder': 'bakebot_bringup'}   # the nodes not named after their package


def _params(node: str) -> dict:
    data = yaml.safe_load(find_config(PACKAGE.get(node, node), f'{node}.yaml').read_text(encoding='utf-8'))
    return data[node]['ros__parameters']


def _plain(value):
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    if is_dataclass(value):
        return asdict(value)
    return value


def _same(yaml_value, code_value) -> bool:
    code_value = _plain(code_value)
    if isinstance(code_value, float) and isinstance(yaml_value, (int, float)) and not isinstance(yaml_value, bool):
        return float(yaml_value) == code_value
    return type(yaml_value) is type(code_value) and yaml_value == code_value


def _disagreements(params: dict, code: dict) -> list:
    return [(name, params[name], _plain(code[name])) for name in params
            if name in code and not _same(params[name], code[name])]


def _field_defaults(obj, prefix: str = '') -> dict:
    return {prefix + f.name: getattr(obj, f.name) for f in fields(obj)}


def test_recipe_parser_yaml_is_parser_config_and_node_parameters():
    pytest.importorskip('rclpy')
    from recipe_parser.node import NODE_PARAMETERS
    from recipe_parser.parser import ParserConfig
    code = dict(_field_defaults(ParserConfig()), **{n: d for n, (d, _desc, _ro) in NODE_PARAMETERS.items()})
    params = _params('recipe_parser')
    assert set(params) == set(code)
    assert _disagreements(params, code) == []


def test_akg_reasoner_yaml_is_reasoner_config():
    from akg_reasoner.reasoner import ReasonerConfig
    code = dict(_field_defaults(ReasonerConfig()), executor_threads=1)   # executor_threads: the node's own
    params = _params('akg_reasoner')
    assert set(params) == set(code)
    assert _disagreements(params, code) == []


def test_bakebot_executive_yaml_is_its_dataclasses():
    pytest.importorskip('rclpy')
    from bakebot_executive.clients import ClientTimeouts
    from bakebot_executive.executor import ExecConfig
    from bakebot_executive.node import PARAMETERS
    from bakebot_executive.primitives import Defaults
    params = _params('bakebot_executive')
    node = {name: default for name, (default, _desc, _range) in PARAMETERS.items()}
    assert set(params) == set(node)
    assert _disagreements(params, node) == []
    # the node's table comes from the dataclasses: check them directly too
    defaults = _field_defaults(Defaults(), 'default_')
    defaults['grasp_orientations'] = defaults.pop('default_grasp_orientations')
    defaults['retry_radius_scale'] = defaults.pop('default_retry_radius_scale')
    defaults.pop('default_temperature_tolerance_c')   # not a parameter
    execution = {f.name: getattr(ExecConfig(), f.name) for f in fields(ExecConfig) if f.name != 'defaults'}
    t = ClientTimeouts()
    timeouts = {'server_wait_s': t.server_wait_s, 'service_timeout_s': t.service_call_s,
                'parse_timeout_s': t.parse_call_s, 'primitive_timeout_s': t.primitive_timeout_s,
                'bridge_liveness_timeout_s': t.liveness_timeout_s, 'cancel_timeout_s': t.cancel_wait_s}
    for code in (defaults, execution, timeouts):
        assert set(code) <= set(params), set(code) - set(params)
        assert _disagreements(params, code) == []


def test_speech_wav_dir_default_is_the_yaml_one():
    from bakebot_executive.speech import Speaker
    assert str(Speaker().wav_dir) == _params('bakebot_executive')['speech_wav_dir']


def test_pr2_sim_bridge_yaml_has_every_primitive_setting():
    from pr2_sim_bridge.primitives import Settings
    code = _field_defaults(Settings())
    params = _params('pr2_sim_bridge')
    assert set(code) <= set(params), set(code) - set(params)
    assert _disagreements(params, code) == []


def test_executive_and_bridge_agree_on_pour_duration_and_mix_repetitions():
    from bakebot_executive.primitives import Defaults
    from pr2_sim_bridge.primitives import Settings
    assert Settings().default_pouring_duration_s == Defaults().pouring_duration_s
    assert Settings().default_repetitions == Defaults().mix_repetitions
    assert Settings().default_radius_fraction == Defaults().mix_radius_fraction_max


def test_bakebot_web_yaml_is_its_parameters_and_settings():
    pytest.importorskip('rclpy')
    from bakebot_web.app import WebConfig
    from bakebot_web.graph import GraphSettings
    from bakebot_web.server import PARAMS
    from bakebot_web.validation import Limits
    params = _params('bakebot_web')
    node = {name: default for name, (default, _desc, _range) in PARAMS.items()}
    assert set(params) == set(node)
    assert _disagreements(params, node) == []
    for code in (_field_defaults(GraphSettings()), _field_defaults(WebConfig()), _field_defaults(Limits())):
        assert _disagreements(params, code) == []


def test_bringup_yaml_respawn_is_the_backoff_policy():
    from bakebot_bringup.supervisor import BackoffPolicy
    cfg = yaml.safe_load(find_config('bakebot_bringup', 'bringup.yaml').read_text(encoding='utf-8'))['bakebot_up']
    b = BackoffPolicy()
    assert (cfg['respawn_initial_delay_s'], cfg['respawn_max_delay_s'], cfg['respawn_stable_after_s']) == \
        (b.initial_s, b.max_s, b.stable_after_s)
