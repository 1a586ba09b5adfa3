# Tests of core/planning in their own list (included from tests/CMakeLists.txt).
specscan_add_test(NAME core.CoverageGapFill SOURCES core/tst_coverage_gap_fill.cpp LIBS specscan_core LABELS core)
specscan_add_test(NAME core.SurfaceCoverage SOURCES core/tst_surface_coverage.cpp LIBS specscan_core LABELS core)
