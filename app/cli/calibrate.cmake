# specscan-cli sources of this command (included from app/CMakeLists.txt).
target_sources(specscan-cli PRIVATE
  cli/cli_calibrate.h
  cli/cli_calibrate.cpp
)
