"""The extended HSS+HMM estimator: Kalman CSS, features, metastate HMMs, the DSS with graft and prune.

Pure numpy (and hmmlearn and scikit-learn for training); no I/O of drives, never imports rerun,
rosbags or the CLI.
"""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
