"""Shared fixtures for the FMPy tests of the built FMU.

The FMU is built by build/fmu (build/test runs it first) at
target/fmu/FanucAM100iB.fmu; FANUC_FMU overrides the path.

Fixtures for any test module here:
- repo_root:          the repository root (pathlib.Path)
- fmu_path:           path of the .fmu (str)
- model_description:  fmpy.model_description.ModelDescription of it
- variables:          {name: ModelVariable}
- vr:                 {name: valueReference}
- unzipped:           folder with the extracted FMU (str)
- make_slave:         make_slave(instance_name="...") -> FMU2Slave, instantiated;
                      every slave made is terminated (if initialized) and freed at teardown
- fmu_binary:         path of binaries/linux64/<modelIdentifier>.so in the extracted FMU
"""
import os
import pathlib

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO_ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO_ROOT / "target" / "fmu" / "FanucAM100iB.fmu"


@pytest.fixture(scope="session")
def repo_root():
    return REPO_ROOT


@pytest.fixture(scope="session")
def fmu_path():
    path = pathlib.Path(os.environ.get("FANUC_FMU") or DEFAULT_FMU)
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run build/fmu (or build/test) first")
    return str(path)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def variables(model_description):
    return {v.name: v for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def vr(variables):
    return {name: v.valueReference for name, v in variables.items()}


@pytest.fixture(scope="session")
def unzipped(fmu_path, tmp_path_factory):
    return extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("fmu")))


@pytest.fixture(scope="session")
def fmu_binary(unzipped, model_description):
    identifier = model_description.coSimulation.modelIdentifier
    return os.path.join(unzipped, "binaries", "linux64", identifier + ".so")


class _Slaves:
    """Makes instantiated FMU2Slave objects and cleans them up."""

    def __init__(self, unzipped, model_description):
        self.unzipped = unzipped
        self.md = model_description
        self.made = []

    def __call__(self, instance_name="instance", logging_on=False, fmi_call_logger=None):
        slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
            fmiCallLogger=fmi_call_logger,
        )
        slave.instantiate(loggingOn=logging_on)
        self.made.append(slave)
        return slave

    def close(self):
        for slave in reversed(self.made):
            try:
                slave.terminate()
            except Exception:
                pass  # not initialized, or already terminated by the test
            try:
                slave.freeInstance()
            except Exception:
                pass
        self.made.clear()


@pytest.fixture
def make_slave(unzipped, model_description):
    slaves = _Slaves(unzipped, model_description)
    yield slaves
    slaves.close()
