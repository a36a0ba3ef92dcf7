"""Tuning: parameter sweeps, identification and joint estimates of model parameters from measurements."""
