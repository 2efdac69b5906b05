"""The test suite (a package, so that tests/conftest.py and tests/agents/conftest.py import
under different names)."""
