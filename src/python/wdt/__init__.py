"""WDT, the wireless digital twin: Python view of the C++ core (module ``wdt._native``)."""
from wdt._native import *  # noqa: F401,F403
from wdt._native import WdtError  # noqa: F401
