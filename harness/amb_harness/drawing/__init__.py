"""Drawings: functions that turn measured data into PNG images, for figures/ and demo/ alike. They run nothing."""
DPI = 110
