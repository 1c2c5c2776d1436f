#pragma once
// Catch2 v2 matcher for CHECK_THROWS_MATCHES(expr, ExceptionType, MessageContains("...")):
// checks the exception's type and a part of its message, and prints the message on failure.
#include <catch2/catch.hpp>
#include <exception>
#include <string>

namespace cavoid::test {

class MessageContains : public Catch::MatcherBase<std::exception> {
 public:
  explicit MessageContains(std::string part) : part_(std::move(part)) {}
  bool match(const std::exception& e) const override { return std::string(e.what()).find(part_) != std::string::npos; }
  std::string describe() const override { return "has a message containing \"" + part_ + "\""; }

 private:
  std::string part_;
};

}  // namespace cavoid::test
