"""The figures the thesis measured on the real BERT, which the simulator at the `real` level is held to
(amb eval sim) and the project's methods are set beside."""

# Table 4.1: the average precision of the tracked hand over the test points, mm along the camera's x, y, z
# and degrees about them.
TABLE_4_1_PRECISION_MM = (1.14, 1.68, 0.31)
TABLE_4_1_PRECISION_DEG = (0.13, 0.10, 0.18)
TRACKING_ACCURACY_MM = 2.0        # Sec. 4.3.2: distances between test points, mean absolute error
BERT_REPEATABILITY_MM = 2.91      # Sec. 3.3.1, Fig. 3.6 (ISO 9283)
BERT_ACCURACY_MM = 30.0           # Sec. 3.3.1: every position within 3 cm of the commanded one
