"""amb's harness: the simulated robot and Kinect, fixtures, metrics, benchmarks and the amb command."""
