"""Geography: local projection, the OpenStreetMap road map, the roadway condition state (RCS)."""

import logging

logging.getLogger(__name__).addHandler(logging.NullHandler())
