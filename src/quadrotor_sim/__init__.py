"""Python side of quadrotor_sim: flight logs and processes (this folder), the
messages (.msg, .srv) and quadrotor_sim.core, the vehicle runtime for batch
flights (built from src/python into the workspace's copy of this package)."""
