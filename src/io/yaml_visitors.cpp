#include "io/yaml_visitors.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace auvplan::io::detail {

std::string shortest_text(double v) {
  // YAML's spellings for the values to_chars writes as "inf" and "nan".
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string text(buf, res.ptr);
  // "1e-05" or "3" are numbers to YAML too; "3" would read back as a whole number,
  // which is fine for a double field.
  return text;
}

void ReadVisitor::vec(const std::string& k, double* data, int n, Need need) {
  std::vector<double> v(data, data + n);
  get(k, v, need);
  if (static_cast<int>(v.size()) != n)
    r_.fail_value(
        k, "has " + std::to_string(v.size()) + " numbers; expected a list of " + std::to_string(n));
  std::copy(v.begin(), v.end(), data);
}

void ReadVisitor::choice(const std::string& k, std::string& token,
                         const std::vector<std::string>& choices, Need n) {
  if (!r_.has(k)) {
    if (n == Need::required) r_.req(k, token);  // throws "is missing"
    return;
  }
  std::string s;
  r_.req(k, s);
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    const std::string near = nearest_key(s, choices);
    r_.fail_value(k, "unknown value '" + s + "'; expected one of " + list +
                         (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  token = s;
}

void ReadVisitor::section(const std::string& k, const std::function<void(Visitor&)>& fn, Need n) {
  MapReader child = r_.child(k, n == Need::required);
  ReadVisitor v(child);
  fn(v);
  child.finish();
}

void ReadVisitor::items(const std::string& k, std::size_t& count,
                        const std::function<void(Visitor&, std::size_t)>& fn, Need n) {
  std::size_t i = 0;
  bool any = false;
  r_.each(k, n == Need::required, [&](MapReader& item, std::size_t index) {
    any = true;
    count = index + 1;
    ReadVisitor v(item);
    fn(v, index);
    ++i;
  });
  if (r_.has(k) && !any) count = 0;
}

void ReadVisitor::mapping_text(const std::string& k, std::string& yaml, Need n) {
  if (n == Need::required && !r_.has(k)) r_.req(k, yaml);  // throws "is missing"
  yaml = r_.mapping_text(k);
}

void WriteVisitor::mapping_text(const std::string& k, std::string& yaml, Need) {
  out_ << YAML::Key << k << YAML::Value << YAML::Load(yaml);
}

void WriteVisitor::numbers(const std::string& k, std::vector<double>& v, Need) {
  out_ << YAML::Key << k << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double x : v) out_ << shortest_text(x);
  out_ << YAML::EndSeq;
}

void WriteVisitor::integers(const std::string& k, std::vector<int>& v, Need) {
  out_ << YAML::Key << k << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int x : v) out_ << x;
  out_ << YAML::EndSeq;
}

void WriteVisitor::vec(const std::string& k, double* data, int n, Need) {
  out_ << YAML::Key << k << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < n; ++i) out_ << shortest_text(data[i]);
  out_ << YAML::EndSeq;
}

void WriteVisitor::section(const std::string& k, const std::function<void(Visitor&)>& fn, Need) {
  out_ << YAML::Key << k << YAML::Value << YAML::BeginMap;
  fn(*this);
  out_ << YAML::EndMap;
}

void WriteVisitor::items(const std::string& k, std::size_t& count,
                         const std::function<void(Visitor&, std::size_t)>& fn, Need) {
  out_ << YAML::Key << k << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < count; ++i) {
    out_ << YAML::Flow << YAML::BeginMap;
    fn(*this, i);
    out_ << YAML::EndMap;
  }
  out_ << YAML::EndSeq;
}

void WriteVisitor::fail(const std::string& k, const std::string& message) {
  throw Error("while writing " + k + ": " + message);
}

void read_with(const YAML::Node& root, SourceMap& map,
               const std::function<void(Visitor&)>& describe) {
  MapReader r(root, "", map);
  ReadVisitor v(r);
  describe(v);
  r.finish();
}

std::string write_with(const std::function<void(Visitor&)>& describe) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  WriteVisitor v(out);
  describe(v);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace auvplan::io::detail
