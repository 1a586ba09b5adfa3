# specscan-cli sources of this command (included from app/CMakeLists.txt).
target_sources(specscan-cli PRIVATE
  cli/cli_devices.h
  cli/cli_devices.cpp
)
target_link_libraries(specscan-cli PRIVATE Qt5::SerialPort)
