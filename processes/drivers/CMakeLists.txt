# Device drivers (cairn-<name>-driver) and the device emulator that stands in for the
# hardware on pseudo-terminals. Protocols live in libs/drivers; these are the bus glue.
add_subdirectory(common)
add_subdirectory(lidar)
add_subdirectory(base)
add_subdirectory(imu)
add_subdirectory(gps)
add_subdirectory(camera)
add_subdirectory(emulator)
