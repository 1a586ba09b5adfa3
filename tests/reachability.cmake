# Tests of this area (included from tests/CMakeLists.txt).
specscan_add_test(NAME core.Reachability SOURCES core/tst_reachability.cpp LIBS specscan_core LABELS core
                  TIMEOUT 300)
specscan_add_test(NAME core.PassVariants SOURCES core/tst_pass_variants.cpp LIBS specscan_core LABELS core
                  TIMEOUT 300)
