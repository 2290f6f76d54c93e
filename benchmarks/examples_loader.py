"""Import an example script of ``examples/`` as a module (the benchmarks
run the examples' applications for a set number of steps)."""

import importlib.util
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def load_example(script):
    path = os.path.join(HERE, '..', 'examples', script)
    spec = importlib.util.spec_from_file_location(script[:-3], path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
