# specscan-cli sources of this command (included from app/CMakeLists.txt).
target_sources(specscan-cli PRIVATE
  cli/cli_scan.h
  cli/cli_scan.cpp
  cli/cli_runs.h
  cli/cli_runs.cpp
  cli/cli_resume.h
  cli/cli_resume.cpp
)
