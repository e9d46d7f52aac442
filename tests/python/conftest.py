"""Shared helpers of the Python module's tests: where the CLI and the scenarios are
(set by CTest, tests/CMakeLists.txt) and running the CLI to compare with."""
import json
import os
import subprocess
from pathlib import Path

import pytest

BIN = Path(os.environ.get("SIDESTEP_BIN", "build/bin")) / "sidestep"
SCENARIOS = Path(os.environ.get("SIDESTEP_SCENARIOS", "scenarios"))
SHIPPED = ["symmetric", "blocking", "biased", "eight"]


def scenario_path(name):
    return SCENARIOS / f"{name}.toml"


def cli(*args, check=True):
    """Runs build/bin/sidestep with the arguments; the CompletedProcess (text)."""
    done = subprocess.run([str(BIN), *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"sidestep {' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}")
    return done


def cli_json(*args):
    """The JSON a command writes with --json - (stdout)."""
    return json.loads(cli(*args, "--json", "-").stdout)


def cli_error(command, *args):
    """The message of a command that must exit 2, without the 'sidestep COMMAND: ' prefix."""
    done = cli(command, *args, check=False)
    assert done.returncode == 2, done.stdout + done.stderr
    prefix = f"sidestep {command}: "
    message = done.stderr.strip()
    assert message.startswith(prefix), message
    return message[len(prefix):]


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
