"""matplotlib as the report uses it: drawn into files, without a display. The backend is chosen
here, once, before pyplot is first imported; every module of the package takes pyplot from here."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (the backend must be chosen first)
