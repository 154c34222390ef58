"""The loader's bounds: what reading one document (a scenario with all its includes) may cost.

Files travel between companies and are read as a hostile user could write them, so the loader
does bounded work whatever the input. Each limit is far above what the shipped library needs
(``tests/unit/spec/test_loader_limits.py`` checks it) and each is reported as a located error
(exit status 2) naming the limit, never a hang, a ``MemoryError`` or a ``RecursionError``.
"""

MAX_FILE_BYTES = 4 * 1024 * 1024
"""Largest file read [bytes]: 4 MiB. The largest shipped file (the B.2 line) is 39 KB, so this
leaves a factor of 100; it stops ``/dev/zero``-like inputs and runaway generated files."""

MAX_TOTAL_BYTES = 16 * 1024 * 1024
"""Most bytes read for one document, its includes counted each time they are read: 16 MiB.
The largest shipped scenario (``annexB2.yaml``) reads 43 KB in all."""

MAX_INCLUDES = 256
"""Most ``include:`` resolutions for one document: 256. Shipped scenarios use 3; this stops an
exponential fan-out (files that include the next one twice) long before it costs anything."""

MAX_ALIASES = 1000
"""Most YAML alias references (``*name``) in one file: 1,000. The shipped files use none."""

MAX_NODES = 250_000
"""Most values (mappings, lists, scalars, keys included) composed or built for one document,
after alias and include expansion: 250,000. The largest shipped document has ~2,700; this
stops alias "billion laughs" bombs in well under a second."""

MAX_DEPTH = 64
"""Deepest nesting of mappings and lists, includes counted: 64 levels; also the longest chain of
files including one another. Shipped files reach 6 levels and a chain of 2 files."""


class Budget:
    """What one document has cost so far: includes resolved, bytes read, nodes composed (from
    the YAML events) and values built (after alias and include expansion)."""

    def __init__(self) -> None:
        self.includes = 0
        self.bytes = 0
        self.composed = 0
        self.built = 0
