#pragma once
// The two Visitors: one reads through MapReader, one writes YAML.

#include <yaml-cpp/yaml.h>

#include "io/visitor.hpp"
#include "io/yaml_reader.hpp"

namespace auvplan::io::detail {

class ReadVisitor final : public Visitor {
 public:
  explicit ReadVisitor(MapReader& r) : r_(r) {}
  bool reading() const override { return true; }
  void num(const std::string& k, double& v, Need n) override { get(k, v, n); }
  void integer(const std::string& k, int& v, Need n) override { get(k, v, n); }
  void u64(const std::string& k, std::uint64_t& v, Need n) override { get(k, v, n); }
  void i64(const std::string& k, std::int64_t& v, Need n) override { get(k, v, n); }
  void integers(const std::string& k, std::vector<int>& v, Need n) override { get(k, v, n); }
  void boolean(const std::string& k, bool& v, Need n) override { get(k, v, n); }
  void text(const std::string& k, std::string& v, Need n) override { get(k, v, n); }
  void numbers(const std::string& k, std::vector<double>& v, Need n) override { get(k, v, n); }
  void vec(const std::string& k, double* data, int n, Need need) override;
  void choice(const std::string& k, std::string& token, const std::vector<std::string>& choices,
              Need n) override;
  void section(const std::string& k, const std::function<void(Visitor&)>& fn, Need n) override;
  void items(const std::string& k, std::size_t& count,
             const std::function<void(Visitor&, std::size_t)>& fn, Need n) override;
  void mapping_text(const std::string& k, std::string& yaml, Need n) override;
  bool has(const std::string& k) const override { return r_.has(k); }
  bool is_list(const std::string& k) const override { return r_.is_list(k); }
  std::vector<std::string> keys() const override { return r_.keys(); }
  [[noreturn]] void fail(const std::string& k, const std::string& message) override {
    r_.fail_value(k, message);
  }

 private:
  template <class T>
  void get(const std::string& k, T& v, Need n) {
    if (n == Need::required)
      r_.req(k, v);
    else
      r_.opt(k, v);
  }
  MapReader& r_;
};

/// The shortest decimal text that reads back as exactly `v` (std::to_chars), so a
/// resolved config written and read again is the same config bit for bit.
std::string shortest_text(double v);

class WriteVisitor final : public Visitor {
 public:
  explicit WriteVisitor(YAML::Emitter& out) : out_(out) {}
  bool reading() const override { return false; }
  void num(const std::string& k, double& v, Need) override {
    out_ << YAML::Key << k << YAML::Value << shortest_text(v);
  }
  void integer(const std::string& k, int& v, Need) override {
    out_ << YAML::Key << k << YAML::Value << v;
  }
  void u64(const std::string& k, std::uint64_t& v, Need) override {
    out_ << YAML::Key << k << YAML::Value << v;
  }
  void i64(const std::string& k, std::int64_t& v, Need) override {
    out_ << YAML::Key << k << YAML::Value << v;
  }
  void integers(const std::string& k, std::vector<int>& v, Need) override;
  void boolean(const std::string& k, bool& v, Need) override {
    out_ << YAML::Key << k << YAML::Value << v;
  }
  void text(const std::string& k, std::string& v, Need) override {
    out_ << YAML::Key << k << YAML::Value << v;
  }
  void numbers(const std::string& k, std::vector<double>& v, Need) override;
  void vec(const std::string& k, double* data, int n, Need) override;
  void choice(const std::string& k, std::string& token, const std::vector<std::string>&,
              Need) override {
    out_ << YAML::Key << k << YAML::Value << token;
  }
  void section(const std::string& k, const std::function<void(Visitor&)>& fn, Need) override;
  void items(const std::string& k, std::size_t& count,
             const std::function<void(Visitor&, std::size_t)>& fn, Need) override;
  void mapping_text(const std::string& k, std::string& yaml, Need) override;
  bool has(const std::string&) const override { return true; }
  bool is_list(const std::string&) const override { return true; }
  std::vector<std::string> keys() const override { return {}; }
  [[noreturn]] void fail(const std::string& k, const std::string& message) override;

 private:
  YAML::Emitter& out_;
};

/// Reads `root` (a mapping) with `describe`, then rejects unknown keys.
void read_with(const YAML::Node& root, SourceMap& map,
               const std::function<void(Visitor&)>& describe);
/// Writes a YAML document with `describe`.
std::string write_with(const std::function<void(Visitor&)>& describe);

}  // namespace auvplan::io::detail
