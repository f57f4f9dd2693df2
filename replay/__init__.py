"""replay: turn a drive log into a Rerun recording of the extended HSS+HMM driver-behaviour estimate."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
