# cosim::bridge: the live TCP serial bridge (Boost.Asio, header-only). No
# thread runs beside avr_run: the engine calls SerialTcpServer::Poll(),
# which never blocks.
add_library(cosim_bridge STATIC
  src/endpoint.cpp
  src/listen.cpp
  src/uart_feeder.cpp
  src/serial_tcp_server.cpp
  src/serial_replay.cpp)
add_library(cosim::bridge ALIAS cosim_bridge)
target_include_directories(cosim_bridge PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_bridge PUBLIC cosim::parts cosim::emulator cosim::base PRIVATE Boost::headers Threads::Threads)
