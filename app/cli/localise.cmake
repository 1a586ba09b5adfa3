# specscan-cli sources of this command (included from app/CMakeLists.txt).
target_sources(specscan-cli PRIVATE
  cli/cli_localise.h
  cli/cli_localise.cpp
  cli/cli_bench_registration.h
  cli/cli_bench_registration.cpp
)
