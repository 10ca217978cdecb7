"""The registered sensing components: depth sensor models and detectors, chosen by name.

A config names its components (``StaticConfig.sensor``, ``StaticConfig.detector``):
names, so that it stays hashable (a ``jit`` static argument), its repr keys the compiled
programs and its files stay readable. Each kind is one ``Registry`` here: the built-ins'
explicit table, the plugins that ``register_sensor`` / ``register_detector`` add, and
those of the kind's entry-point group (``gsnbv_jax.sensors``, ``gsnbv_jax.detectors``),
loaded on the first look-up. ``Registry.resolve`` is the one way from a name to its
component; an unknown name is refused in one line naming the field and the registered
names. ``check`` runs it on a config where configs are built
(``planners.catalog.replace_static``: presets, sweep files, ``--sensor``), so a bad name
stops before any compile or write; ``trial.make_context`` and ``sense.sense_view``
resolve the names they run.

The built-in models live where their kind does (``sim.sensor``, ``perception.detector``,
``perception.realistic``); the table sits here, above them all, so that no module
registers anything as a side effect of being imported (docs/scores.md "Sensing models").
"""

from __future__ import annotations

import importlib.metadata
import types
import warnings
from collections.abc import Iterable

from gsnbv_jax.config import StaticConfig
from gsnbv_jax.perception import detector, realistic
from gsnbv_jax.perception.detector import Detector
from gsnbv_jax.sim import sensor
from gsnbv_jax.sim.sensor import SensorModel


class Registry[C: (SensorModel, Detector)]:
    """One kind of named component: its built-ins (fixed), plugins and entry points.

    ``kind`` names it in errors ("sensor"); ``cls`` is the type every entry is (each has
    a ``name``); ``group`` is the entry-point group its plugins register through. An
    entry point names a component (registered as it is), a callable (called with no
    arguments: it registers) or a module (imported: it registers)."""

    def __init__(self, kind: str, cls: type[C], builtin: Iterable[C], group: str) -> None:
        self.kind, self.cls, self.group = kind, cls, group
        self._entries: dict[str, C] = {}
        for found in builtin:
            self._add(found)
        self.builtin: tuple[str, ...] = tuple(self._entries)
        self._plugins_loaded = False

    def _add(self, component: C, plugin: bool = False) -> None:
        if not isinstance(component, self.cls):
            raise TypeError(f"a {self.kind} registers as a {self.cls.__name__}, got {component!r}")
        if not component.name.isidentifier():
            raise ValueError(f"{self.kind} name must be an identifier, got {component.name!r}")
        if plugin and component.name in self.builtin:
            raise ValueError(f"{self.kind} {component.name!r} is built in; choose another name")
        self._entries[component.name] = component

    def register(self, component: C) -> C:
        """Add a plugin's component under its name (a plugin's again: replaced); the name
        of a built-in is refused."""
        self._add(component, plugin=True)
        return component

    def remove(self, name: str) -> None:
        """Forget a plugin's component (tests); a built-in stays."""
        if name in self.builtin:
            raise ValueError(f"{self.kind} {name!r} is built in")
        self._entries.pop(name, None)

    def names(self) -> tuple[str, ...]:
        """Every registered name, plugins included, sorted."""
        self._load_plugins()
        return tuple(sorted(self._entries))

    def __contains__(self, name: object) -> bool:
        self._load_plugins()
        return name in self._entries

    def resolve(self, name: str, field: str | None = None) -> C:
        """The component registered as ``name``; otherwise one line naming ``field``
        (default: the kind) and the registered names."""
        self._load_plugins()
        found = self._entries.get(name)
        if found is None:
            names = ", ".join(self.names())
            raise ValueError(f"{field or self.kind} must be one of {names}, got {name!r}")
        return found

    def _load_plugins(self) -> None:
        """Load every entry point of ``group``, once; one that fails is reported and
        skipped (a broken plugin must not stop the rest)."""
        if self._plugins_loaded:
            return
        self._plugins_loaded = True
        for ep in importlib.metadata.entry_points(group=self.group):
            try:
                obj = ep.load()
                if isinstance(obj, self.cls):
                    self.register(obj)
                elif callable(obj) and not isinstance(obj, types.ModuleType):
                    obj()
            except Exception as err:  # noqa: BLE001
                warnings.warn(
                    f"{self.kind} plugin {ep.name} ({ep.value}) failed to load: {err!r}",
                    stacklevel=2,
                )


SENSOR_BUILTIN: tuple[SensorModel, ...] = (sensor.IDEAL, sensor.REALISTIC)
# "ideal" and "labels" are one detector (the label stand-in of SPEC §2) under two names.
DETECTOR_BUILTIN: tuple[Detector, ...] = (
    detector.label_detector,
    detector.LABELS,
    realistic.realistic_detector,
)
SENSORS = Registry[SensorModel]("sensor", SensorModel, SENSOR_BUILTIN, "gsnbv_jax.sensors")
DETECTORS = Registry[Detector]("detector", Detector, DETECTOR_BUILTIN, "gsnbv_jax.detectors")


def register_sensor(model: SensorModel) -> SensorModel:
    """Make ``model`` the sensor called ``model.name`` (``StaticConfig.sensor``, a sweep's
    ``[static] sensor``; ``--sensor`` too where a detector has the name); a plugin calls
    this (or names the model in a ``gsnbv_jax.sensors`` entry point) before building its
    config."""
    return SENSORS.register(model)


def register_detector(found: Detector) -> Detector:
    """Make ``found`` the detector called ``found.name`` (``StaticConfig.detector``, a
    sweep's ``[static] detector``; ``--sensor`` too where a sensor has the name); or name
    it in a ``gsnbv_jax.detectors`` entry point."""
    return DETECTORS.register(found)


def check(static: StaticConfig) -> None:
    """Refuse a config whose sensor or detector is not registered, naming the field."""
    SENSORS.resolve(static.sensor, "sensor")
    DETECTORS.resolve(static.detector, "detector")


def sensing_names() -> tuple[str, ...]:
    """The names ``--sensor`` takes: each picks the sensor and the detector it names, so
    it must name both."""
    sensors = set(SENSORS.names())
    return tuple(name for name in DETECTORS.names() if name in sensors)
