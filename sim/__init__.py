"""SUMO-based drive simulator: real OSM networks, background traffic, drives in the contract format."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
