"""Design of the glove itself, run offline: which segments K IMUs should sit on
(:mod:`~glove.design.layout_optimisation`, the ``optimize-layout`` command)."""
