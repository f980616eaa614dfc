"""Synergy model of hand postures (paper eqs. 26-28): PCA over the 20 joints, a DIP(PIP) curve, and the
files it is fitted from. ``load_synergy_model()`` gives the shipped model (``resources/synergy_model.json``)."""

from glove.lazy_exports import lazy_exports

# Imported at first use: fit reads the CyberGlove files through scipy; the joint solver and the metrics need
# dip and model alone.
__getattr__, __dir__ = lazy_exports(__name__, {
    "glove.synergy.dip": ("DIP_COUPLING", "DIP_COUPLING_SD_RAD", "DipCurve", "dip_from_pip", "dip_sd_rad",
                          "fit_dip_curve"),
    "glove.synergy.fit": ("fit_synergy", "fit_synergy_arrays"),
    "glove.synergy.model": ("SynergyModel", "load_synergy_model", "read_synergy_model"),
})

__all__ = [
    "DIP_COUPLING", "DIP_COUPLING_SD_RAD", "DipCurve", "SynergyModel", "dip_from_pip", "dip_sd_rad", "fit_dip_curve",
    "fit_synergy", "fit_synergy_arrays", "load_synergy_model", "read_synergy_model",
]  # fmt: skip
