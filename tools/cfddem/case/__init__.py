"""Case set-up: caseParameters (parameters.py) and the case writer / reference formulas (casekit.py)."""
