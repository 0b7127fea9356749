# cosim::live: the --live / `cosim view` web page and its HTTP + WebSocket
# server (Boost.Beast, header-only), polled from the engine's yields like
# the serial TCP bridge. The page is one HTML file with its script and style
# inline, compiled into the library (embed_page.cmake), so an installed
# cosim needs no file beside it and the page needs no network.
set(_page "${CMAKE_CURRENT_SOURCE_DIR}/page/live.html")
set(_page_cpp "${CMAKE_CURRENT_BINARY_DIR}/live_page.cpp")
add_custom_command(OUTPUT "${_page_cpp}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${_page} -DOUTPUT=${_page_cpp} -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake"
  DEPENDS "${_page}" "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake"
  COMMENT "Embedding the live page")
add_library(cosim_live STATIC
  src/live_server.cpp
  src/push_log.cpp
  "${_page_cpp}")
add_library(cosim::live ALIAS cosim_live)
target_include_directories(cosim_live PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(cosim_live PUBLIC cosim::bridge cosim::base PRIVATE Boost::headers Threads::Threads)
