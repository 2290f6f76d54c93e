import os
import sys

import pytest

# Before anything loads OpenMP, which reads it once.
os.environ.setdefault('OMP_WAIT_POLICY', 'PASSIVE')

from sph_dem.app import load_example  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def scheme_equations(scheme):
    """Every equation of a scheme, stage by stage and group by group."""
    return [eq for stage in scheme.get_equations().groups
            for group in stage for eq in group.equations]


def equation_rows(scheme):
    """(equation class, dest, sources) of every equation of a scheme."""
    return [(type(eq).__name__, eq.dest, tuple(eq.sources or ()))
            for eq in scheme_equations(scheme)]


def example_scene(app, argv):
    """The particle arrays of an example's Application for ``argv``: the
    steps of ``Application.setup`` (PySPH 1.0b2's, private) up to
    ``create_particles``, without creating the solver or compiling the
    equations; what needs the solver (e.g. its step) is not set."""
    app.set_args(argv)
    app._parse_command_line(force=True)
    app._process_command_line()
    return {pa.name: pa for pa in app.create_particles()}


@pytest.fixture
def automate():
    """The checkout's automate.py, imported as a module."""
    sys.path.insert(0, ROOT)
    import automate
    return automate


@pytest.fixture
def run_example(tmp_path):
    """Run an example's Application with arguments; return its app."""
    def run(name, cls, *args):
        app = getattr(load_example(name), cls)()
        app.run(['-q', '-d', str(tmp_path / name)] + list(args))
        return app
    return run
