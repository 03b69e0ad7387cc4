// SPDX-License-Identifier: Apache-2.0
#include "services/viewer/viewer_server.h"

#include <array>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <set>
#include <stdexcept>
#include <thread>

#include "igmpc/logging.h"
#include "igmpc/viewer/foxglove_protocol.h"
#include "services/viewer/viewer_pages.h"

namespace igmpc::viewer {
// Named, not anonymous: ViewerServer::Impl holds a Hub (GCC's -Wsubobject-linkage).
namespace server_internal {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using Message = std::shared_ptr<const std::string>;

class WebSocketSession;

/// What the sessions share; touched on the server's thread only.
struct Hub {
  std::size_t max_queued_messages = 0;
  Message snapshot = std::make_shared<const std::string>("{\"type\":\"waiting\"}");
  std::set<std::shared_ptr<WebSocketSession>> sessions;
  std::atomic<int> clients{0};
  std::atomic<int> listeners{0};  // pages, and Foxglove clients with a subscription
  /// Per FoxgloveChannel (its value): the Foxglove clients subscribed to it.
  std::array<std::atomic<int>, 16> channel_subscribers{};
};

/// One WebSocket client: a page (updates of the snapshot) or a Foxglove client.
class WebSocketSession : public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(tcp::socket&& socket, bool foxglove, Hub& hub)
      : ws_(std::move(socket)), foxglove_(foxglove), hub_(hub) {}

  bool foxglove() const { return foxglove_; }
  const FoxgloveSubscriptions& subscriptions() const { return subscriptions_; }

  void start(http::request<http::string_body> request) {
    const bool foxglove = foxglove_;
    ws_.set_option(
        websocket::stream_base::decorator([foxglove](websocket::response_type& response) {
          response.set(http::field::server, "igmpc-viewer");
          if (foxglove)
            response.set(http::field::sec_websocket_protocol, std::string(kFoxgloveSubprotocol));
        }));
    ws_.async_accept(request,
                     beast::bind_front_handler(&WebSocketSession::onAccept, shared_from_this()));
  }

  void send(Message message, bool binary) {
    if (closed_) return;
    if (queue_.size() >= hub_.max_queued_messages) {
      log()->warn("viewer: a client fell {} messages behind; disconnected", queue_.size());
      close();
      return;
    }
    queue_.push_back({std::move(message), binary});
    if (queue_.size() == 1) write();
  }

  void close() {
    if (closed_) return;
    closed_ = true;
    if (hub_.sessions.erase(shared_from_this()) > 0) --hub_.clients;
    setListening(false);
    countSubscriptions(true);
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  struct Queued {
    Message data;
    bool binary = false;
  };

  void onAccept(beast::error_code error) {
    if (error) {
      log()->debug("viewer: WebSocket handshake failed: {}", error.message());
      return;
    }
    hub_.sessions.insert(shared_from_this());
    ++hub_.clients;
    log()->info("viewer: {} connected", foxglove_ ? "a Foxglove client" : "a page");
    if (foxglove_) {
      send(std::make_shared<const std::string>(foxgloveServerInfo("igmpc-viewer")), false);
      send(std::make_shared<const std::string>(foxgloveAdvertise()), false);
    } else {
      send(hub_.snapshot, false);
      setListening(true);
    }
    read();
  }

  void setListening(bool listening) {
    if (listening == listening_) return;
    listening_ = listening;
    hub_.listeners += listening ? 1 : -1;
  }

  // Keeps hub_.channel_subscribers in step with this client's subscriptions (none once closed).
  void countSubscriptions(bool closed) {
    for (std::uint32_t channel = 0; channel < hub_.channel_subscribers.size(); ++channel) {
      const bool now =
          !closed && !subscriptions_.subscribers(static_cast<FoxgloveChannel>(channel)).empty();
      const bool before = counted_.contains(channel);
      if (now == before) continue;
      hub_.channel_subscribers[channel] += now ? 1 : -1;
      if (now) {
        counted_.insert(channel);
      } else {
        counted_.erase(channel);
      }
    }
  }

  void read() {
    ws_.async_read(buffer_,
                   beast::bind_front_handler(&WebSocketSession::onRead, shared_from_this()));
  }

  void onRead(beast::error_code error, std::size_t) {
    if (error) {
      close();
      return;
    }
    if (foxglove_ && ws_.got_text()) {
      const std::string reply =
          subscriptions_.handleClientMessage(beast::buffers_to_string(buffer_.data()));
      if (!reply.empty()) {
        log()->warn("viewer: {}", reply);
        send(std::make_shared<const std::string>(foxgloveStatus(1, reply)), false);
      }
      setListening(subscriptions_.size() > 0);
      countSubscriptions(false);
    }
    buffer_.consume(buffer_.size());
    read();
  }

  void write() {
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(*queue_.front().data),
                    beast::bind_front_handler(&WebSocketSession::onWrite, shared_from_this()));
  }

  void onWrite(beast::error_code error, std::size_t) {
    if (error) {
      close();
      return;
    }
    queue_.pop_front();
    if (!queue_.empty() && !closed_) write();
  }

  websocket::stream<beast::tcp_stream> ws_;
  bool foxglove_;
  Hub& hub_;
  beast::flat_buffer buffer_;
  std::deque<Queued> queue_;
  FoxgloveSubscriptions subscriptions_;
  bool closed_ = false;
  bool listening_ = false;
  std::set<std::uint32_t> counted_;  // channels this client counts in hub_.channel_subscribers
};

/// One HTTP request: a page file, the snapshot, or the upgrade to a WebSocket session.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Hub& hub) : stream_(std::move(socket)), hub_(hub) {}

  void start() {
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, request_,
                     beast::bind_front_handler(&HttpSession::onRead, shared_from_this()));
  }

 private:
  void onRead(beast::error_code error, std::size_t) {
    if (error) return;
    const std::string target(request_.target());
    if (websocket::is_upgrade(request_)) {
      const std::string protocols(request_[http::field::sec_websocket_protocol]);
      const bool foxglove = protocols.find(kFoxgloveSubprotocol) != std::string::npos;
      if (!foxglove && target != "/ws") {
        respond(http::status::not_found, "text/plain",
                "WebSocket endpoints: /ws, or "
                "subprotocol foxglove.websocket.v1\n");
        return;
      }
      stream_.expires_never();
      std::make_shared<WebSocketSession>(stream_.release_socket(), foxglove, hub_)
          ->start(std::move(request_));
      return;
    }
    if (request_.method() != http::verb::get) {
      respond(http::status::method_not_allowed, "text/plain", "GET only\n");
    } else if (target == "/snapshot.json") {
      respond(http::status::ok, "application/json", *hub_.snapshot);
    } else if (const std::optional<ViewerPage> page = viewerPage(target)) {
      respond(http::status::ok, page->content_type, std::string(page->body));
    } else {
      respond(http::status::not_found, "text/plain", "not found: " + target + "\n");
    }
  }

  void respond(http::status status, std::string_view content_type, std::string body) {
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    response->set(http::field::server, "igmpc-viewer");
    response->set(http::field::content_type, std::string(content_type));
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(false);
    response->body() = std::move(body);
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code, std::size_t) {
                        beast::error_code ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                      });
  }

  beast::tcp_stream stream_;
  Hub& hub_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

}  // namespace server_internal

using namespace server_internal;

struct ViewerServer::Impl {
  net::io_context io;
  tcp::acceptor acceptor{io};
  Hub hub;
  int port = 0;  // as bound (options.port 0: the one the system chose)
  std::thread thread;

  void accept() {
    acceptor.async_accept([this](beast::error_code error, tcp::socket socket) {
      if (error) return;  // closed: the server is stopping
      std::make_shared<HttpSession>(std::move(socket), hub)->start();
      accept();
    });
  }
};

ViewerServer::ViewerServer(const ViewerServerOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->hub.max_queued_messages = options.max_queued_messages;
  try {
    const tcp::endpoint endpoint(net::ip::make_address(options.address),
                                 static_cast<unsigned short>(options.port));
    impl_->acceptor.open(endpoint.protocol());
    impl_->acceptor.set_option(net::socket_base::reuse_address(true));
    impl_->acceptor.bind(endpoint);
    impl_->acceptor.listen();
    impl_->port = impl_->acceptor.local_endpoint().port();
  } catch (const std::exception& error) {
    throw std::runtime_error("igmpc-viewer: cannot listen on " + options.address + ":" +
                             std::to_string(options.port) + ": " + error.what());
  }
  impl_->accept();
  impl_->thread = std::thread([this] { impl_->io.run(); });
}

ViewerServer::~ViewerServer() {
  net::post(impl_->io, [impl = impl_.get()] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    const auto sessions = impl->hub.sessions;
    for (const auto& session : sessions) session->close();
    impl->io.stop();
  });
  impl_->thread.join();
}

int ViewerServer::port() const { return impl_->port; }

void ViewerServer::publishSnapshot(std::string snapshot) {
  Message message = std::make_shared<const std::string>(std::move(snapshot));
  net::post(impl_->io, [impl = impl_.get(), message] {
    impl->hub.snapshot = message;
    const auto sessions = impl->hub.sessions;
    for (const auto& session : sessions) {
      if (!session->foxglove()) session->send(message, false);
    }
  });
}

void ViewerServer::publishFoxglove(FoxgloveChannel channel, std::string payload,
                                   std::uint64_t timestamp_ns) {
  auto shared_payload = std::make_shared<const std::string>(std::move(payload));
  net::post(impl_->io, [impl = impl_.get(), channel, shared_payload, timestamp_ns] {
    const auto sessions = impl->hub.sessions;
    for (const auto& session : sessions) {
      if (!session->foxglove()) continue;
      for (std::uint32_t id : session->subscriptions().subscribers(channel)) {
        session->send(std::make_shared<const std::string>(
                          foxgloveMessageData(id, timestamp_ns, *shared_payload)),
                      true);
      }
    }
  });
}

int ViewerServer::clients() const { return impl_->hub.clients.load(); }

int ViewerServer::listeners() const { return impl_->hub.listeners.load(); }

bool ViewerServer::subscribed(FoxgloveChannel channel) const {
  const auto index = static_cast<std::size_t>(channel);
  return index < impl_->hub.channel_subscribers.size() &&
         impl_->hub.channel_subscribers[index].load() > 0;
}

}  // namespace igmpc::viewer
