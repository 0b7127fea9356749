# Every sketch here is real Arduino Mega firmware; the co-simulator runs the
# same ELF that would be flashed.
add_subdirectory(fixtures)
add_subdirectory(pendulum)
