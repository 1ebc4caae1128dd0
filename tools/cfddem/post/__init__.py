"""Post-processing of cfdDem runs: LIGGGHTS dumps, the Lacey mixing index, bed
statistics, time-series CSVs and PNG plots/snapshots.  Uses only numpy and matplotlib
(Debian's python3-numpy, python3-matplotlib: run with /usr/bin/python3)."""
