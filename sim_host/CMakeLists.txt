# Host-only: the plant simulator, scenarios, metrics and the auv-sim main program.
