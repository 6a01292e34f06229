"""bakebot_commander without DDS: the clients' argument handling, the outcome table, the import, the packaging."""
import io
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from rich.console import Console

SRC = Path(__file__).resolve().parents[2]
ROOT = SRC.parent


def _parser():
    import argparse

    from bakebot_commander.cli_common import add_recipe_args
    parser = argparse.ArgumentParser(prog='t')
    add_recipe_args(parser)
    return parser


def _read(argv):
    from bakebot_commander.cli_common import read_recipe
    parser = _parser()
    return read_recipe(parser.parse_args(argv), parser)


def test_recipe_from_text_and_file(tmp_path):
    path = tmp_path / 'r.txt'
    path.write_bytes('Cream the butter. Bake at 180 °C.'.encode())
    assert _read(['Add the sugar.']) == 'Add the sugar.'
    assert _read(['-f', str(path)]) == 'Cream the butter. Bake at 180 °C.'


@pytest.mark.parametrize('argv, message', [
    (['text', '-f', 'x.txt'], 'not both'),
    ([], 'no recipe'),
    (['-f', 'no/such/file.txt'], 'cannot read'),
])
def test_bad_recipe_input_is_a_clear_usage_error(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        _read(argv)
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_oversized_recipe_file_is_refused(tmp_path, capsys):
    from bakebot_commander.cli_common import MAX_RECIPE_BYTES
    path = tmp_path / 'big.txt'
    path.write_bytes(b'a' * (MAX_RECIPE_BYTES + 1))
    with pytest.raises(SystemExit):
        _read(['-f', str(path)])
    assert 'the limit is' in capsys.readouterr().err


@pytest.mark.parametrize('module, argv', [('send', []), ('run', ['x', '--help-answer', 'maybe'])])
def test_clients_reject_bad_arguments_before_touching_ros(module, argv):
    import importlib

    import rclpy
    main = importlib.import_module(f'bakebot_commander.{module}').main
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    assert not rclpy.ok()


def test_importing_the_commander_starts_no_ros():
    import rclpy

    from bakebot_commander.commander import BakebotCommander
    assert callable(BakebotCommander.execute)
    assert not rclpy.ok()


def test_outcome_table_has_one_row_per_step():
    from bakebot_interfaces.action import ExecuteRecipe
    from bakebot_interfaces.msg import StepOutcome

    from bakebot_commander.run import outcome_table
    steps = [StepOutcome(step_index=0, sentence='Soften the butter.', primitive='mix', outcome='succeeded',
                         attempts=1),
             StepOutcome(step_index=1, sentence='Grease the tray.', primitive='human', outcome='skipped',
                         attempts=0, detail='no greasing primitive')]
    result = ExecuteRecipe.Result(success=False, outcome='done_with_deviations', message='1 skipped', steps=steps)
    table = outcome_table(result)
    assert table.row_count == 2
    out = io.StringIO()
    Console(file=out, width=200).print(table)
    text = out.getvalue()
    assert 'outcome: done_with_deviations - 1 skipped' in text
    assert 'no greasing primitive' in text and 'Soften the butter.' in text


def _manifest_deps(package_xml: Path) -> set[str]:
    root = ET.parse(package_xml).getroot()
    return {e.text.strip() for e in root if e.tag in ('depend', 'exec_depend', 'build_depend')}


def test_commander_and_web_depend_on_no_node_package():
    """Like nav2_simple_commander: the API needs the interfaces, never a node package (nor the bring-up)."""
    node_packages = {ET.parse(p).getroot().findtext('name') for p in SRC.glob('*/package.xml')
                     if (p.parent / 'setup.py').is_file()}   # the ament_python ones, not the interfaces
    node_packages -= {'bakebot_commander', 'bakebot_web'}
    assert 'bakebot_bringup' in node_packages
    for user in ('bakebot_commander', 'bakebot_web'):
        assert not _manifest_deps(SRC / user / 'package.xml') & node_packages, user
    assert 'bakebot_interfaces' in _manifest_deps(SRC / 'bakebot_commander' / 'package.xml')


def test_every_console_script_is_defined_once():
    owners: dict[str, list[str]] = {}
    for setup in sorted(SRC.glob('*/setup.py')):
        for name in re.findall(r"'([\w-]+) = [\w.]+:\w+'", setup.read_text()):
            owners.setdefault(name, []).append(setup.parent.name)
    assert owners.get('bakebot-send') == ['bakebot_commander']
    assert owners.get('bakebot-run') == ['bakebot_commander']
    assert {n: o for n, o in owners.items() if len(o) > 1} == {}
