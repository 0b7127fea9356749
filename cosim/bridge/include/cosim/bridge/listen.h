#pragma once
// The listening socket both servers open (--serial-tcp, --live).
// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <boost/asio/ip/tcp.hpp>
#include <string>

#include "cosim/bridge/endpoint.h"

namespace cosim::bridge {

// Opens `acceptor` on `endpoint` (an address, or a host name it resolves),
// listening and non-blocking; returns the bound port (port 0 picks one).
// Throws std::runtime_error starting with `what` (e.g. "--live 127.0.0.1:0").
std::uint16_t Listen(boost::asio::ip::tcp::acceptor& acceptor, const Endpoint& endpoint, const std::string& what);

}  // namespace cosim::bridge
