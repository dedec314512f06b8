// The --server URL of `curio remote`, taken apart once (tools/remote/server_url).
#include <gtest/gtest.h>

#include "tools/remote/server_url.h"

namespace curio::remote {
namespace {

TEST(ServerUrlTest, ReadsHostPortAndPrefix) {
  const ServerUrl u = parse_server_url("http://127.0.0.1:8080");
  EXPECT_EQ(u.host, "127.0.0.1");
  EXPECT_EQ(u.port, 8080);
  EXPECT_EQ(u.prefix, "");
  EXPECT_EQ(u.authority(), "127.0.0.1:8080");
  EXPECT_EQ(u.target("/api/maps"), "/api/maps");

  const ServerUrl proxied = parse_server_url("HTTP://curio.example.org/lab/curio/");
  EXPECT_EQ(proxied.host, "curio.example.org");
  EXPECT_EQ(proxied.port, 80);
  EXPECT_EQ(proxied.prefix, "/lab/curio");
  EXPECT_EQ(proxied.authority(), "curio.example.org");
  EXPECT_EQ(proxied.target("/api/health"), "/lab/curio/api/health");
  EXPECT_EQ(proxied.text(), "http://curio.example.org/lab/curio");
}

TEST(ServerUrlTest, TakesTheShortFormAndIpv6) {
  const ServerUrl short_form = parse_server_url("localhost:9000");
  EXPECT_EQ(short_form.host, "localhost");
  EXPECT_EQ(short_form.port, 9000);

  const ServerUrl v6 = parse_server_url("http://[::1]:8080/");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.port, 8080);
  EXPECT_EQ(v6.authority(), "[::1]:8080");
  EXPECT_EQ(v6.text(), "http://[::1]:8080");
  EXPECT_EQ(parse_server_url("[::1]").authority(), "[::1]");
}

TEST(ServerUrlTest, RefusesWhatItCannotUseSayingWhy) {
  const auto refusal = [](const char* text) {
    try {
      parse_server_url(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("https://example.org").find("https is not supported"), std::string::npos);
  EXPECT_NE(refusal("ftp://example.org").find("scheme must be http"), std::string::npos);
  EXPECT_NE(refusal("http://example.org:0").find("port must be a number from 1 to 65535"), std::string::npos);
  EXPECT_NE(refusal("http://example.org:65536").find("65535"), std::string::npos);
  EXPECT_NE(refusal("http://example.org:80a").find("'80a'"), std::string::npos);
  EXPECT_NE(refusal("http://example.org:").find("port is empty"), std::string::npos);
  EXPECT_NE(refusal("http://").find("no host"), std::string::npos);
  EXPECT_NE(refusal("http://:8080").find("no host"), std::string::npos);
  EXPECT_NE(refusal("http://user:secret@example.org").find("--token"), std::string::npos);
  EXPECT_NE(refusal("http://example.org/?x=1").find("no query"), std::string::npos);
  EXPECT_NE(refusal("http://[::1:8080").find("closing ']'"), std::string::npos);
  EXPECT_NE(refusal("http://exa mple.org").find("host holds"), std::string::npos);
  // Every refusal shows what a URL looks like.
  EXPECT_NE(refusal("http://").find("http://HOST[:PORT][/PREFIX]"), std::string::npos);
}

TEST(ServerUrlTest, EscapesQueryValues) {
  EXPECT_EQ(query_escape("fields.png"), "fields.png");
  EXPECT_EQ(query_escape("my map & more=1"), "my%20map%20%26%20more%3D1");
  EXPECT_EQ(query_escape("é"), "%C3%A9");
  EXPECT_EQ(query_escape("a/b?c#d"), "a%2Fb%3Fc%23d");
}

}  // namespace
}  // namespace curio::remote
