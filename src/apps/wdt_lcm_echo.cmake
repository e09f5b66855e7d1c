wdt_add_app(wdt_lcm_echo SOURCES wdt_lcm_echo.cpp DEPS wdt::telemetry wdt_lcmtypes_cpp PkgConfig::LCM)
