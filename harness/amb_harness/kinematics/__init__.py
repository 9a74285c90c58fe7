"""The arm's kinematic model on the harness side: reading the model files the onboard code writes."""
