#include "io/document.hpp"

#include "io/yaml_visitors.hpp"

namespace auvplan::io::detail {

struct Document::Impl {
  Impl(const std::string& yaml, const std::string& name)
      : map(name), root(parse_yaml(yaml, name)) {}
  SourceMap map;
  YAML::Node root;
};

Document::Document(const std::string& yaml, const std::string& name)
    : impl_(std::make_unique<Impl>(yaml, name)) {}

Document::~Document() = default;

void Document::read(const std::function<void(Visitor&)>& describe) {
  read_with(impl_->root, impl_->map, describe);
}

LocatedIssue Document::locate(const Issue& issue) const { return impl_->map.locate(issue); }

}  // namespace auvplan::io::detail
