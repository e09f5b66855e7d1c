"""WDT's Python side: PPO trainer, .wdtm exporter and analysis tools over the C++ simulator."""
__version__ = "0.1.0"
