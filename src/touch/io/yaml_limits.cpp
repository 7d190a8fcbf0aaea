#include "touch/io/yaml_limits.h"

#include <sys/stat.h>

#include <fstream>
#include <map>
#include <set>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "touch/input_error.h"
#include "touch/text.h"

namespace sticky::yamlread {

namespace {

class LimitChecker : public YAML::EventHandler {
 public:
  LimitChecker(std::string file, const YamlLimits& limits) : file_(std::move(file)), limits_(limits) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) fail(mark, "document", "more than one YAML document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, "~", 1); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (atKey()) fail(mark, "key", "a map key cannot be an alias");
    auto it = sizes_.find(anchor);
    leaf(mark, 0, "", it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    if (!text::validUtf8(value)) fail(mark, "encoding", "not valid UTF-8: '" + text::printable(value, 40) + "'");
    leaf(mark, anchor, value, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false;
    bool at_key = true;            // maps: the next node is a key
    YAML::anchor_t anchor = 0;
    std::size_t nodes_before = 0;  // nodes_ when the collection started
    std::set<std::string> keys;
  };

  bool atKey() const { return !stack_.empty() && stack_.back().map && stack_.back().at_key; }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& field, const std::string& what) const {
    throw InputError(file_, mark.line >= 0 ? mark.line + 1 : 0, field, what);
  }
  void count(const YAML::Mark& mark, std::size_t n) {
    nodes_ += n;
    if (nodes_ > limits_.max_nodes)
      fail(mark, "nodes", "more than " + std::to_string(limits_.max_nodes) +
                         " YAML nodes (aliases expanded): the file is larger than any scenario needs");
  }
  // A value in the current collection has been read: a map alternates key, value.
  void advance() {
    if (!stack_.empty() && stack_.back().map) stack_.back().at_key = !stack_.back().at_key;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& value, std::size_t n) {
    if (atKey()) {
      const std::string key = text::printable(value, 60);
      if (!stack_.back().keys.insert(value).second) fail(mark, key, "duplicate key '" + key + "'");
    }
    count(mark, n);
    if (anchor) sizes_[anchor] = n;
    advance();
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    if (atKey()) fail(mark, "key", "a map key must be a plain string, not a list or map");
    if (stack_.size() >= limits_.max_depth)
      fail(mark, "nesting", "nested deeper than " + std::to_string(limits_.max_depth) + " levels");
    count(mark, 1);
    Frame f;
    f.map = map;
    f.anchor = anchor;
    f.nodes_before = nodes_ - 1;
    stack_.push_back(std::move(f));
  }
  void close() {
    const Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor) sizes_[f.anchor] = nodes_ - f.nodes_before;
    advance();
  }

  std::string file_;
  YamlLimits limits_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, std::size_t> sizes_;  // anchor -> nodes it stands for
  std::size_t nodes_ = 0;
  int documents_ = 0;
};

}  // namespace

void checkYamlFile(const std::string& path, const YamlLimits& limits) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, 0, "", "cannot open file");
  if (static_cast<std::size_t>(st.st_size) > limits.max_bytes)
    throw InputError(path, 1, "size", "file of " + std::to_string(st.st_size) + " bytes, more than the budget of " +
                                          std::to_string(limits.max_bytes) + " (--max-file-kb)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  LimitChecker checker(path, limits);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "", "YAML syntax: " + text::printable(e.msg, 120));
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 1, "YAML", text::printable(e.msg, 120));
  }
}

}  // namespace sticky::yamlread
