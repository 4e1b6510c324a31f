"""Studies built on the analyses: parameter sweeps on Dask, calibration, the paper's reproduction,
run-ups of several variants in parallel processes, the liquid's charts and report."""
