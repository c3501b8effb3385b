import pathlib
import sys

# tests/reference_impact.py and friends are plain modules beside the tests.
sys.path.insert(0, str(pathlib.Path(__file__).parent))
