"""WDT, the wireless digital twin: Python view of the C++ core (module ``wdt._native``).
``wdt.gym`` holds the gymnasium environments (``gymnasium.make("wdt/Nav-v0", map="P", target=7)``
works after ``import wdt``)."""
from wdt._native import *  # noqa: F401,F403
from wdt._native import WdtError  # noqa: F401

try:  # register wdt/Nav-v0 lazily (the entry point imports wdt.gym on make)
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - gymnasium is pinned in tools/setup/requirements.txt
    _gymnasium = None
if _gymnasium is not None and "wdt/Nav-v0" not in _gymnasium.registry:
    _gymnasium.register(id="wdt/Nav-v0", entry_point="wdt.gym:WdtNavEnv")
