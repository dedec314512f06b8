#include "tools/remote/http_client.h"

#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/http.hpp>
#include <limits>

#include "core/util/version.h"
#include "tools/remote/deadline_io.h"
#include "tools/remote/transport_error.h"

namespace curio::remote {

namespace beast = boost::beast;
namespace http = beast::http;
using Kind = TransportError::Kind;

namespace {

std::string header_value(const http::fields& fields, http::field name) {
  const auto it = fields.find(name);
  return it == fields.end() ? std::string() : std::string(it->value());
}

std::string media_type(std::string value) {
  value = value.substr(0, value.find(';'));
  while (!value.empty() && value.back() == ' ') value.pop_back();
  for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return value;
}

[[noreturn]] void fail(const beast::error_code& ec, const std::string& doing, const ServerUrl& server) {
  if (ec == beast::error::timeout)
    throw TransportError(Kind::kTimeout, doing + " " + server.text() + " timed out (--request-timeout-s)");
  if (ec == http::error::body_limit || ec == http::error::header_limit)
    throw TransportError(Kind::kBadAnswer, "the answer of " + server.text() + " is larger than this client accepts");
  throw TransportError(Kind::kBadAnswer, doing + " " + server.text() + " failed: " + error_text(ec));
}

template <class Body>
void prepare(http::request<Body>& req, const HttpRequest& request, const ServerUrl& server, const std::string& token) {
  const http::verb verb = http::string_to_verb(request.method);
  if (verb == http::verb::unknown) throw std::invalid_argument("unknown HTTP method " + request.method);
  req.method(verb);
  req.target(server.target(request.path));
  req.version(11);
  req.set(http::field::host, server.authority());
  req.set(http::field::user_agent, std::string("curio-remote/") + curio_version());
  req.set(http::field::accept, "application/json, text/csv, */*");
  if (!token.empty()) req.set(http::field::authorization, "Bearer " + token);
  if (!request.content_type.empty()) req.set(http::field::content_type, request.content_type);
  req.prepare_payload();
}

}  // namespace

HttpClient::HttpClient(ServerUrl server, std::string token, ClientLimits limits)
    : server_(std::move(server)), token_(std::move(token)), limits_(limits) {}

HttpAnswer HttpClient::send(const HttpRequest& request) const { return exchange(request, nullptr); }

HttpAnswer HttpClient::download(const std::string& path, const std::filesystem::path& file) const {
  HttpRequest request;
  request.path = path;
  return exchange(request, &file);
}

HttpAnswer HttpClient::exchange(const HttpRequest& request, const std::filesystem::path* download_to) const {
  DeadlineIo io(Clock::now() + limits_.request_timeout);
  beast::tcp_stream stream(io.context());
  connect_to(io, stream, server_);
  stream.expires_at(io.deadline());
  const auto cancel = [&stream] { stream.cancel(); };

  // The request. A write that fails may still have an answer behind it (a 413
  // sent before an over-large upload was read): it is read before judging.
  beast::error_code write_error;
  if (!request.body_file.empty()) {
    http::request<http::file_body> req;
    req.body().open(request.body_file.c_str(), beast::file_mode::scan, write_error);
    if (write_error) throw std::runtime_error("cannot read " + request.body_file.string() + ": " + error_text(write_error));
    prepare(req, request, server_, token_);
    write_error = io.run([&](auto handler) { http::async_write(stream, req, handler); }, cancel);
  } else {
    http::request<http::string_body> req;
    req.body() = request.body;
    prepare(req, request, server_, token_);
    write_error = io.run([&](auto handler) { http::async_write(stream, req, handler); }, cancel);
  }
  if (write_error == beast::error::timeout) fail(write_error, "sending to", server_);

  beast::flat_buffer buffer;
  http::response_parser<http::empty_body> head;
  head.header_limit(64 * 1024);
  // Judged below, once the status says which bound applies (not boost::none: Beast 1.74
  // compares a declared length with it as if it were 0).
  head.body_limit(std::numeric_limits<std::uint64_t>::max());
  beast::error_code ec = io.run([&](auto handler) { http::async_read_header(stream, buffer, head, handler); }, cancel);
  if (ec) fail(write_error ? write_error : ec, "reading the answer of", server_);

  HttpAnswer answer;
  const auto& header = head.get();
  answer.status = static_cast<int>(header.result_int());
  answer.content_type = media_type(header_value(header, http::field::content_type));
  answer.retry_after = header_value(header, http::field::retry_after);
  answer.location = header_value(header, http::field::location);

  // A declared length over the bound is refused before a byte of the body is
  // read; a chunked body is held to it as it comes (the parsers' body_limit).
  const bool to_file = download_to && answer.status / 100 == 2;
  const std::uint64_t bound = to_file ? limits_.max_download_bytes : limits_.max_answer_bytes;
  if (head.content_length() && *head.content_length() > bound) fail(http::error::body_limit, "", server_);

  if (to_file) {
    const std::filesystem::path part = download_to->string() + ".part";
    http::response_parser<http::file_body> body(std::move(head));
    body.body_limit(limits_.max_download_bytes);
    body.get().body().open(part.c_str(), beast::file_mode::write, ec);
    if (ec) throw std::runtime_error("cannot write " + part.string() + ": " + error_text(ec));
    ec = io.run([&](auto handler) { http::async_read(stream, buffer, body, handler); }, cancel);
    body.get().body().close();
    if (ec) {
      std::filesystem::remove(part);
      fail(ec, "downloading from", server_);
    }
    std::filesystem::rename(part, *download_to);
  } else {
    http::response_parser<http::string_body> body(std::move(head));
    body.body_limit(limits_.max_answer_bytes);
    ec = io.run([&](auto handler) { http::async_read(stream, buffer, body, handler); }, cancel);
    if (ec) fail(ec, "reading the answer of", server_);
    answer.body = std::move(body.get().body());
  }
  beast::error_code ignored;
  stream.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
  return answer;
}

}  // namespace curio::remote
