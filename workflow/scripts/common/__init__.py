"""Modules that several workflow scripts import (docs/workflow.md)."""
