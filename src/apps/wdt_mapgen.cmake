# The library target is already called wdt_mapgen (module mapgen), so the app target gets
# another name and the executable keeps the documented one.
wdt_add_app(wdt_mapgen_cli SOURCES wdt_mapgen.cpp DEPS wdt::mapgen)
set_target_properties(wdt_mapgen_cli PROPERTIES OUTPUT_NAME wdt_mapgen)
