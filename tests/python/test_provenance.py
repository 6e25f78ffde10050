"""Every --json document of the command says what made it: program, version, commit, command
line and units (cli/provenance.hpp); the module's results say the same with its call."""

import anomdiff

KEYS = {"program", "version", "commit", "build_type", "interface", "command_line", "units"}


def check(block, words):
    assert set(block) == KEYS
    assert block["program"] == "anomdiff"
    assert block["version"] == anomdiff.__version__
    assert block["commit"] and block["units"]
    assert block["command_line"][1:1 + len(words)] == words


def test_each_commands_json_carries_its_provenance(cli):
    for args, units in ((["qgaussian", "--q", "1.5"], "dimensionless"),
                        (["nlde", "--nu", "2", "--t", "2", "--cells", "40"], "the equation's own")):
        code, document, _ = cli(*args, json_name="o.json")
        assert code == 0
        check(document["provenance"], args)
        assert document["provenance"]["interface"] == "command line"
        assert document["provenance"]["units"].startswith(units)


def test_module_results_carry_the_call():
    result = anomdiff.nlde.solve(2.0, cells=40, t=2.0)
    assert result["provenance"]["interface"] == "python"
    assert result["provenance"]["command_line"][0] == "anomdiff.nlde.solve"
