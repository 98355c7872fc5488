"""Modules that several workflow scripts import (README, *The workflow*)."""
