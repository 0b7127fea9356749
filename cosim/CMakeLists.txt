# The rooms of the co-simulator, bottom up. Each room is a library that links
# only what its rule below allows (cmake/CosimRoom.cmake checks it at
# configure time); its README says what it is for.
include(CosimRoom)

# What each room may link, directly. NO_SIMAVR: not even through another.
cosim_room_rule(base NO_SIMAVR ALLOWS cosim::plant)
cosim_room_rule(image NO_SIMAVR ALLOWS cosim::base PkgConfig::LIBELF)
cosim_room_rule(record NO_SIMAVR ALLOWS cosim::base)
cosim_room_rule(steps NO_SIMAVR ALLOWS cosim::base cosim::plant)
cosim_room_rule(emulator ALLOWS cosim::image cosim::base simavr::patched)
cosim_room_rule(parts ALLOWS cosim::emulator cosim::base cosim::plant)
cosim_room_rule(profile ALLOWS cosim::emulator cosim::image cosim::base)
cosim_room_rule(lockstep ALLOWS cosim::parts cosim::emulator cosim::image cosim::record cosim::steps cosim::base
                cosim::plant)
cosim_room_rule(scenario NO_SIMAVR ALLOWS cosim::base cosim::image cosim::record cosim::steps cosim::plant
                Eigen3::Eigen Threads::Threads yaml-cpp cosim::compare)
cosim_room_rule(compare NO_SIMAVR ALLOWS cosim::base yaml-cpp)
cosim_room_rule(bridge ALLOWS cosim::parts cosim::emulator cosim::base Boost::headers Threads::Threads)
cosim_room_rule(live ALLOWS cosim::bridge cosim::base Boost::headers Threads::Threads)

cosim_room(base LINKS cosim::plant)
# libelf: the ELF reader (elf_image.cpp) reads sections and symbols without the emulator.
cosim_room(image LINKS cosim::base PkgConfig::LIBELF)
cosim_room(record LINKS cosim::base)
add_subdirectory(steps)
cosim_room(emulator LINKS cosim::image cosim::base simavr::patched)
cosim_room(parts LINKS cosim::emulator cosim::base cosim::plant)
cosim_room(profile LINKS cosim::emulator cosim::image cosim::base)
cosim_room(lockstep LINKS cosim::parts cosim::emulator cosim::image cosim::record cosim::steps cosim::base cosim::plant)

foreach(dir compare scenario bridge live app)
  add_subdirectory(${dir})
endforeach()

cosim_check_rooms()
