#include "cosim/bridge/listen.h"

#include <stdexcept>

namespace cosim::bridge {

std::uint16_t Listen(boost::asio::ip::tcp::acceptor& acceptor, const Endpoint& endpoint, const std::string& what) {
  namespace asio = boost::asio;
  using tcp = asio::ip::tcp;
  boost::system::error_code ec;
  tcp::endpoint bound;
  const auto address = asio::ip::make_address(endpoint.host, ec);
  if (!ec) {
    bound = tcp::endpoint(address, endpoint.port);
  } else {
    tcp::resolver resolver(acceptor.get_executor());
    const auto results = resolver.resolve(endpoint.host, std::to_string(endpoint.port), ec);
    if (ec || results.empty()) throw std::runtime_error(what + ": cannot resolve host: " + ec.message());
    bound = *results.begin();
  }
  acceptor.open(bound.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(bound, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (!ec) acceptor.non_blocking(true, ec);
  if (ec) throw std::runtime_error(what + ": " + ec.message());
  return acceptor.local_endpoint().port();
}

}  // namespace cosim::bridge
