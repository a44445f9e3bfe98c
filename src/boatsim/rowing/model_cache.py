"""The offline model of a boat, kept: in memory within a process and on disk across processes.

Building a rowing model (:func:`boatsim.rowing.assembly.rowing_model`: the floating equilibrium, the hydrostatic
table and its check, Michell's wave curve, the cross-flow stations) takes seconds; the race it serves, a fraction of
one. A model is therefore kept under a key that is a SHA-256 digest of every input of the build: the content of the
boat (every field of every dataclass in it, arrays by their bytes, dtype and shape), the build's options, the
boatsim version and a fingerprint of the source of the build (the assembly and every module of the package it
imports, transitively, as :mod:`boatsim.kernel_cache` stamps the kernels), so that an edit of the code rebuilds. A
hit is the same model the build would return. In memory the last :data:`MEMORY_ENTRIES` models are kept (least
recently used first out); on disk each is one pickle file in ``$BOATSIM_CACHE/rowing-models`` (default
``~/.cache/boatsim/rowing-models``), written atomically, so that a reader sees a complete file or none. An input
whose content cannot be digested (an object that is neither a dataclass, an array, a number, a string nor a
container of them) is built without the cache.

A study of thousands of boats would leave thousands of files (a model is about 1 MB): every cache directory is
kept under a size, :func:`cache_size_limit` (``$BOATSIM_CACHE_MB``, default 2048 MB), by removing its least
recently used files when a write would take it over (:class:`DirectoryBudget`). A file's modification time is
its last use (a read refreshes it), so that the files a study keeps reading stay; a file removed while another
process wanted it is rebuilt there.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import pickle
from collections import OrderedDict
from collections.abc import Callable
from enum import Enum
from functools import cache
from pathlib import Path

import numpy as np

from boatsim import __version__
from boatsim.atomic import write_bytes_atomically
from boatsim.errors import InputError
from boatsim.kernel_cache import imported_modules, kernel_fingerprint, package_modules

BUILD_MODULE = "boatsim.rowing.assembly"
"""The module whose source, with all it imports from the package, the key's fingerprint covers."""

MEMORY_ENTRIES = 16
"""Models kept in memory within a process."""

CACHE_SUBDIRECTORY = "rowing-models"
"""Directory of the model files under the boatsim cache."""

STEADY_STROKE_SUBDIRECTORY = "steady-strokes"
"""Directory, beside the models, of the steady strokes' efforts and the force levels that meet a target."""

MOTION_CHECK_SUBDIRECTORY = "motion-checks"
"""Directory, beside the models, of the scenario checks' verdicts (:mod:`boatsim.io.model_limits`)."""

DEFAULT_CACHE_MB = 2048.0
"""Default size limit of each cache directory [MB]."""


class UndigestibleInput(TypeError):
    """An input of the build whose content has no digest: the model is built without the cache."""


def _feed(digest, value) -> None:
    """Add the content of ``value`` to ``digest`` (a hashlib object), tagged by its type."""
    if value is None or isinstance(value, bool | int | str | Enum):
        digest.update(f"{type(value).__name__}:{value!r};".encode())
    elif isinstance(value, float | np.floating):
        digest.update(f"float:{float(value).hex()};".encode())
    elif isinstance(value, np.ndarray):
        array = np.ascontiguousarray(value)
        digest.update(f"array:{array.dtype.str}:{array.shape};".encode())
        digest.update(array.tobytes())
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        digest.update(f"dataclass:{type(value).__module__}.{type(value).__qualname__}(".encode())
        for item in dataclasses.fields(value):
            digest.update(f"{item.name}=".encode())
            _feed(digest, getattr(value, item.name))
        digest.update(b");")
    elif isinstance(value, dict):
        digest.update(b"dict{")
        for key in sorted(value, key=repr):
            _feed(digest, key)
            _feed(digest, value[key])
        digest.update(b"};")
    elif isinstance(value, list | tuple):
        digest.update(f"{type(value).__name__}[".encode())
        for item in value:
            _feed(digest, item)
        digest.update(b"];")
    else:
        raise UndigestibleInput(f"no content digest for {type(value).__qualname__}")


@cache
def build_fingerprint(module: str = BUILD_MODULE) -> str:
    """SHA-256 of the sources of ``module`` (default :data:`BUILD_MODULE`) and of every package module it imports,
    transitively."""
    modules = package_modules()
    pending, reached = [module], {module}
    while pending:
        source = modules[pending.pop()].read_text(encoding="utf-8")
        for imported in imported_modules(source, modules) - reached:
            reached.add(imported)
            pending.append(imported)
    return kernel_fingerprint(sorted(modules[name] for name in reached))


def content_key(*inputs, module: str = BUILD_MODULE) -> str:
    """SHA-256 hex digest of the content of ``inputs``, the boatsim version and the :func:`build_fingerprint` of
    ``module``, the code that turns the inputs into the cached value."""
    digest = hashlib.sha256(f"boatsim {__version__} {build_fingerprint(module)};".encode())
    for value in inputs:
        _feed(digest, value)
    return digest.hexdigest()


def boatsim_cache_directory() -> Path:
    """The boatsim cache: ``$BOATSIM_CACHE``, else ``$XDG_CACHE_HOME/boatsim``, else ``~/.cache/boatsim``."""
    if "BOATSIM_CACHE" in os.environ:
        return Path(os.environ["BOATSIM_CACHE"])
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "boatsim"


def model_cache_directory() -> Path:
    """Directory of the model files: ``rowing-models`` in the boatsim cache (:func:`boatsim_cache_directory`)."""
    return boatsim_cache_directory() / CACHE_SUBDIRECTORY


def cache_size_limit() -> int:
    """Largest size of one cache directory [bytes]: ``$BOATSIM_CACHE_MB`` megabytes, default 2048.

    Raises
    ------
    InputError
        If the variable is not a positive number.
    """
    text = os.environ.get("BOATSIM_CACHE_MB")
    if text is None:
        return int(DEFAULT_CACHE_MB * 2**20)
    try:
        megabytes = float(text)
    except ValueError:
        megabytes = math.nan
    if not megabytes > 0.0 or not math.isfinite(megabytes):
        raise InputError("BOATSIM_CACHE_MB", text, "a positive number of megabytes")
    return int(megabytes * 2**20)


def touch(path: Path) -> None:
    """Mark a cache file as just used (its modification time), so that pruning keeps it longest."""
    try:
        os.utime(path)
    except OSError:
        pass


def _listing(directory: Path) -> list[tuple[int, int, str]]:
    """(modification time [ns], size [bytes], path) of every file in ``directory``; none if it is unreadable."""
    entries = []
    try:
        with os.scandir(directory) as listing:
            for entry in listing:
                try:
                    if entry.is_file():
                        status = entry.stat()
                        entries.append((status.st_mtime_ns, status.st_size, entry.path))
                except OSError:
                    continue
    except OSError:
        return []
    return entries


def prune(directory: Path, limit: int) -> int:
    """Remove the least recently used files of ``directory`` until the rest take at most ``limit`` bytes.

    Returns the size the remaining files take [bytes]. Files another process removes meanwhile are passed over.
    """
    entries = _listing(directory)
    total = sum(size for _, size, _ in entries)
    for _, size, path in sorted(entries):
        if total <= limit:
            break
        try:
            os.remove(path)
        except OSError:
            continue
        total -= size
    return total


class DirectoryBudget:
    """Keeps one cache directory under :func:`cache_size_limit` without listing it at every write.

    The directory is listed (and pruned) at the first write and whenever the size known from that listing
    plus this process's writes since would exceed the limit, or after :data:`RECOUNT_WRITES` writes, since
    other processes write there too. Listing 9000 small files takes about 0.1 s, more than a steady stroke.
    """

    RECOUNT_WRITES = 256

    def __init__(self) -> None:
        self._known: int | None = None
        self._writes = 0

    def wrote(self, directory: Path, size: int) -> None:
        """Account for a file of ``size`` bytes just written to ``directory``; prune it when due."""
        limit = cache_size_limit()
        self._writes += 1
        if self._known is None or self._known + size > limit or self._writes >= self.RECOUNT_WRITES:
            self._known = prune(directory, limit)
            self._writes = 0
        else:
            self._known += size


class ModelCache:
    """Models by content key: a least-recently-used memory of :data:`MEMORY_ENTRIES`, then the disk.

    Parameters
    ----------
    directory : Path, optional
        Disk directory; default :func:`model_cache_directory`, read when first needed.
    """

    def __init__(self, directory: Path | None = None) -> None:
        self._directory = directory
        self._memory: OrderedDict[str, object] = OrderedDict()
        self._budget = DirectoryBudget()
        self.builds = 0
        self.disk_reads = 0

    @property
    def directory(self) -> Path:
        """The disk directory."""
        return self._directory or model_cache_directory()

    def clear_memory(self) -> None:
        """Forget the models kept in memory (the disk files stay)."""
        self._memory.clear()

    def get(self, key: str, build: Callable[[], object]):
        """The model under ``key``: from memory, else from disk, else ``build()`` (then kept in both)."""
        if key in self._memory:
            self._memory.move_to_end(key)
            return self._memory[key]
        path = self.directory / f"{key}.pickle"
        model = self._read(path)
        if model is None:
            model = build()
            self.builds += 1
            data = pickle.dumps(model, protocol=pickle.HIGHEST_PROTOCOL)
            write_bytes_atomically(path, data)
            self._budget.wrote(self.directory, len(data))
        else:
            self.disk_reads += 1
            touch(path)
        self._memory[key] = model
        while len(self._memory) > MEMORY_ENTRIES:
            self._memory.popitem(last=False)
        return model

    @staticmethod
    def _read(path: Path):
        """The model pickled at ``path``, or None when there is none or it cannot be read (then rebuilt)."""
        try:
            data = path.read_bytes()
        except OSError:
            return None
        try:
            return pickle.loads(data)
        except (pickle.UnpicklingError, EOFError, AttributeError, ImportError, TypeError, ValueError):
            return None


MODEL_CACHE = ModelCache()
"""The process's model cache."""


class ValueCache:
    """Small JSON values (numbers, strings, lists and dicts of them) by content key, in memory and on disk.

    The steady strokes that a power or split target is solved on take a fraction of a second each and a target
    takes several, and a scenario's motion check rows every stroke type; their results are kept like the models
    (:class:`ModelCache`), one JSON file per key, written atomically, and any number of them in memory.

    Parameters
    ----------
    directory : Path, optional
        Disk directory; default ``subdirectory`` of the boatsim cache (:func:`boatsim_cache_directory`).
    subdirectory : str
        The default directory's name.
    """

    def __init__(self, directory: Path | None = None, *, subdirectory: str = STEADY_STROKE_SUBDIRECTORY) -> None:
        self._directory = directory
        self._subdirectory = subdirectory
        self._memory: dict[str, object] = {}
        self._budget = DirectoryBudget()
        self.computations = 0

    @property
    def directory(self) -> Path:
        """The disk directory."""
        return self._directory or boatsim_cache_directory() / self._subdirectory

    def clear_memory(self) -> None:
        """Forget the values kept in memory (the disk files stay)."""
        self._memory.clear()

    def get(self, key: str, compute: Callable[[], object]):
        """The value under ``key``: from memory, else from disk, else ``compute()`` (then kept in both)."""
        if key in self._memory:
            return self._memory[key]
        path = self.directory / f"{key}.json"
        value = self._read(path)
        if value is None:
            value = compute()
            self.computations += 1
            data = json.dumps(value).encode()
            write_bytes_atomically(path, data)
            self._budget.wrote(self.directory, len(data))
        else:
            touch(path)
        self._memory[key] = value
        return value

    @staticmethod
    def _read(path: Path):
        """The value stored at ``path``, or None when there is none or it cannot be read (then computed)."""
        try:
            return json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None


STEADY_STROKE_CACHE = ValueCache()
"""The process's cache of steady-stroke efforts and target force levels."""

MOTION_CHECK_CACHE = ValueCache(subdirectory=MOTION_CHECK_SUBDIRECTORY)
"""The process's cache of the scenario checks that passed (:mod:`boatsim.io.scenario`)."""
