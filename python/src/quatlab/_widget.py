"""The base of every quatlab widget: one anywidget per element, its attributes as traits.

The classes themselves (Rotation, Slerp, ...) are generated from the elements' manifest,
custom-elements.json, by the project's build (quatlab/_elements.py).
"""

from __future__ import annotations

import math
import numbers
import pathlib
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import anywidget
import traitlets

_STATIC = pathlib.Path(__file__).parent / "static"

#: What an event callback receives: the event's detail, as JSON data.
Detail = Dict[str, Any]


class Attribute(traitlets.TraitType):  # type: ignore[type-arg]
    """An element attribute as a trait: its text, or None when the attribute is absent.

    Python values are written as the attribute would be: a number as it prints, a sequence of
    numbers (a tuple, a list, a NumPy array) as numbers separated by spaces, a sequence of
    words as words separated by spaces; True and False set and remove a boolean attribute.
    What Python can check is checked here (a wrong type, a word outside an attribute's list)
    and raises ValueError naming the trait; the rest is the element's to check, and it says
    what is wrong in its own alert, in the output.
    """

    default_value = None
    allow_none = True
    info_text = "an attribute's text"

    def __init__(self, attribute: str, kind: str = "text", values: Sequence[str] = (), help: str = "") -> None:
        super().__init__(default_value=None, allow_none=True, help=help)
        self.attribute = attribute
        self.kind = kind
        self.values: Tuple[str, ...] = tuple(values)

    def validate(self, obj: Any, value: Any) -> Optional[str]:
        return attribute_text(f"{type(obj).__name__}.{self.name}", self.kind, self.values, value)


def attribute_text(where: str, kind: str, values: Sequence[str], value: Any) -> Optional[str]:
    """`value` as the text of an attribute (None: absent), or ValueError saying why not."""
    if value is None:
        return None
    if isinstance(value, bool):
        if kind == "boolean":
            return "" if value else None
        raise ValueError(f"{where}: takes text or numbers, not {value!r} (only boolean attributes take True or False)")
    if kind == "boolean" and isinstance(value, str) and value.strip().lower() in ("false", "0", "no"):
        raise ValueError(f"{where}: a boolean attribute is on whenever it is present; use False (or None) to turn it off, not {value!r}")
    if hasattr(value, "tolist") and not isinstance(value, (str, numbers.Number)):
        value = value.tolist()  # a NumPy array or scalar
    if isinstance(value, numbers.Real):
        if values:
            raise ValueError(f"{where}: {value!r} is not one of {_words(values)}")
        if not math.isfinite(value):
            raise ValueError(f"{where}: {value!r} is not a finite number")
        return str(value)
    if isinstance(value, str):
        if values and value.strip().lower() not in values:
            raise ValueError(f"{where}: {value!r} is not one of {_words(values)}")
        return value
    if isinstance(value, (list, tuple)):
        items = list(value)
        if items and all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in items):
            if not all(math.isfinite(v) for v in items):
                raise ValueError(f"{where}: {value!r} holds a number that is not finite")
            return " ".join(str(v) for v in items)
        if all(isinstance(v, str) for v in items):
            if values:
                return attribute_text(where, kind, values, " ".join(items))
            return " ".join(items)
        raise ValueError(f"{where}: a sequence of numbers or of words, not {value!r}")
    raise ValueError(f"{where}: takes text, a number or a sequence of numbers, not {type(value).__name__} {value!r}")


def _words(values: Sequence[str]) -> str:
    quoted = [repr(v) for v in values]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " or " + quoted[-1]


def Property(help: str = "") -> Any:
    """A property the element reports (read-only in Python), as JSON data: a quaternion as [w, x, y, z]."""
    return traitlets.Any(None, allow_none=True, read_only=True, help=help).tag(sync=True)


def LastEvent(event: str) -> Any:
    """The detail of the element's last `event` (read-only), as the event's callbacks get it."""
    return traitlets.Any(None, allow_none=True, read_only=True, help=f"the detail of the last {event} event")


class QuatlabWidget(anywidget.AnyWidget):  # type: ignore[misc]
    """A quatlab element in a notebook. Subclasses name the element and its traits."""

    # Small: anywidget evaluates it once per widget; it asks for the full module once per page.
    _esm = _STATIC / "quatlab-widget-loader.js"
    _tag = traitlets.Unicode("").tag(sync=True)
    #: trait name -> the element's attribute (`storage_key` -> `storage-key`).
    _attributes = traitlets.Dict(value_trait=traitlets.Unicode()).tag(sync=True)
    #: trait name -> the element's property reported back (one named as an attribute reports
    #: into that attribute's trait, as its text).
    _properties = traitlets.Dict(value_trait=traitlets.Unicode()).tag(sync=True)
    _events = traitlets.List(traitlets.Unicode()).tag(sync=True)
    #: the element's methods Python may call (the view calls no other).
    _methods = traitlets.List(traitlets.Unicode()).tag(sync=True)

    def __init__(self, **kwargs: Any) -> None:
        settable = [name for name, trait in self.traits().items() if isinstance(trait, Attribute)]
        unknown = [name for name in kwargs if name not in settable]
        if unknown:
            raise TypeError(f"{type(self).__name__}() has no attribute {', '.join(map(repr, unknown))}: it takes {', '.join(sorted(settable))}")
        self._callbacks: Dict[str, List[Callable[[Detail], Any]]] = {}
        super().__init__(**kwargs)
        self.on_msg(self._on_element_message)

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        # An attribute must not hide what ipywidgets needs (a `layout` attribute is `layout_`).
        for name, value in vars(cls).items():
            if isinstance(value, (Attribute, traitlets.Any)) and any(name in vars(base) for base in QuatlabWidget.__mro__):
                raise TypeError(f"{cls.__name__}.{name} would hide ipywidgets' {name}: the generator must rename it")

    def _on_event(self, event: str, callback: Callable[[Detail], Any], remove: bool) -> None:
        callbacks = self._callbacks.setdefault(event, [])
        if remove:
            if callback in callbacks:
                callbacks.remove(callback)
        elif not callable(callback):
            raise ValueError(f"{type(self).__name__}.on_{_short(event)}: the callback must be callable, not {callback!r}")
        else:
            callbacks.append(callback)

    def _call(self, method: str, *args: Any) -> None:
        self.send({"method": method, "args": list(args)})

    def _on_element_message(self, _widget: Any, content: Any, _buffers: Any) -> None:
        if isinstance(content, dict) and content.get("request") == "module":
            self.send({"module": _full_module()})
            return
        if not isinstance(content, dict) or not isinstance(content.get("event"), str):
            return
        event, detail = content["event"], content.get("detail")
        last = f"last_{_short(event)}"
        if self.has_trait(last):
            self.set_trait(last, detail)
        for callback in list(self._callbacks.get(event, [])):
            callback(detail)


_module: Optional[str] = None


def _full_module() -> str:
    """quatlab-widget.js, read once: what the loader asks for, once per page."""
    global _module
    if _module is None:
        _module = (_STATIC / "quatlab-widget.js").read_text(encoding="utf-8")
    return _module


def _short(event: str) -> str:
    """`quatlab-answer` → `answer` (the names of `on_answer` and `last_answer`)."""
    return event[len("quatlab-"):].replace("-", "_") if event.startswith("quatlab-") else event.replace("-", "_")
