"""The real reference data the engine is measured on: where the shared data lives
(:mod:`~glove.datasets.shared_data`) and the CyberGlove finger motion read onto the hand model's joints
(:mod:`~glove.datasets.cyberglove`)."""
