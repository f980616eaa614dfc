"""Files the engine writes: recordings (:mod:`~glove.files.recording`) and the atomic, user-only writes every
patient file goes through (:mod:`~glove.files.private_files`)."""
