"""What the flights tell: per-sample metrics, ensemble statistics, the
static hold-offset formula, Sobol' indices and the convergence of the
answers; computation only, no FMU is flown and no file written here."""
