"""The glove as a device: what it says about itself (:mod:`~glove.hardware.device`, counts to SI units) and
which segment each of its IMUs sits on (:mod:`~glove.hardware.layouts`)."""
