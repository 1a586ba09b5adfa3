# Tests of this area (included from tests/CMakeLists.txt).
# The record store test reads the database directly (what the store must refuse) and forks a writer it kills.
specscan_add_test(NAME core.RecordStore SOURCES core/tst_record_store.cpp LIBS specscan_core SQLite::SQLite3
                  LABELS core TIMEOUT 120)
specscan_add_test(NAME core.Recipe SOURCES core/tst_recipe.cpp LIBS specscan_core nlohmann_json::nlohmann_json
                  LABELS core)
