"""Workflow tests (README, *The workflow*). The `built` fixture builds the paper's figures once per test
session in a temporary copy of the workflow; tests that only dry-run against it share it,
tests that change files make their own copy."""

from pathlib import Path

import pytest

from workflow_helpers import copy_workflow, snakemake


@pytest.fixture(scope="session")
def built(tmp_path_factory) -> Path:
    """A copy of the workflow with the paper's figures built in it."""
    tree = copy_workflow(tmp_path_factory.mktemp("built"))
    snakemake(tree, "--cores", "2", "paper")
    return tree
