"""The package's Python tooling (numpy + matplotlib, Debian's python3).

    cfddem.case   setting a case up: caseParameters (the one parameter file of a bed case),
                  casekit (the case writer and the independent reference formulas of the
                  validation cases and tests)
    cfddem.post   post-processing: particle dumps, Lacey index, bed height, agglomerates,
                  the progress monitor of a running case, the report (plots, snapshots)
"""
