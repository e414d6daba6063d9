"""quatlab in notebooks: its elements as anywidgets (JupyterLab, Notebook 7, VS Code, Colab).

>>> import quatlab
>>> w = quatlab.Rotation(axis=(0, 0, 1), angle="90deg", vector=(1, 0, 0))
>>> w.angle = "45deg"    # the view turns

One class per element, generated from the elements' manifest when the package is built:
Rotation, Slerp, Exercise, Hypersphere, and each element added later.
"""

from ._elements import *  # noqa: F401,F403  (the generated classes)
from ._elements import __all__ as _classes
from ._elements import __version__
from ._widget import QuatlabWidget

__all__ = [*_classes, "QuatlabWidget", "__version__"]
