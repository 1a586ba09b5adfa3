# specscan_devices: device interfaces, drivers and simulators. Depends on core; no Qt Widgets/Gui, no VTK.
add_library(specscan_devices STATIC
  device.h device.cpp
)
specscan_target_defaults(specscan_devices)
target_link_libraries(specscan_devices PUBLIC specscan_core)
