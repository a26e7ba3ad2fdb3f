#include "geometry/mesh_file_checks.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <vector>

namespace limbic {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Defect = std::optional<std::string>;

/// Deeper nesting than this (XML elements, JSON arrays and objects) is refused: assimp reads
/// Collada nodes and glTF JSON (rapidjson) recursively.
constexpr int kMaxNesting = 128;
/// Most elements one glTF accessor may declare.
constexpr std::uint64_t kMaxAccessorCount = std::uint64_t{1} << 28;
/// Most vertices the nodes of a glTF file may place (a mesh is copied once per node using it).
constexpr std::uint64_t kMaxPlacedVertices = std::uint64_t{1} << 25;

Defect tooLarge(const std::string& path) {
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) return "cannot read the file size: " + error.message();
  if (size > kMaxMeshFileBytes) {
    return "file of " + std::to_string(size) + " bytes exceeds the limit of " +
           std::to_string(kMaxMeshFileBytes) + " bytes";
  }
  return std::nullopt;
}

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Nesting depth of XML elements, roughly: a start tag opens one, an end tag or "/>" closes
/// one; declarations, comments and processing instructions open none.
int xmlNesting(const std::string& text) {
  int depth = 0, deepest = 0;
  for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i + 1)) {
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (next == '/') {
      --depth;
    } else if (next != '?' && next != '!') {
      const std::size_t end = text.find('>', i);
      if (end == std::string::npos) break;
      if (text[end - 1] != '/') deepest = std::max(deepest, ++depth);
    }
  }
  return deepest;
}

/// Every `name="N"` attribute must hold a decimal number no larger than `limit`.
Defect attributeDefect(const std::string& text, const std::string& name, std::uintmax_t limit) {
  const std::string key = " " + name + "=";
  for (std::size_t i = text.find(key); i != std::string::npos; i = text.find(key, i + 1)) {
    const std::size_t open = i + key.size();
    const char quote = open < text.size() ? text[open] : '\0';
    const std::size_t close = text.find(quote, open + 1);
    if ((quote != '"' && quote != '\'') || close == std::string::npos) {
      return "an attribute '" + name + "' without a quoted value";
    }
    std::uintmax_t value = 0;
    const char* first = text.data() + open + 1;
    const char* last = text.data() + close;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last) {
      return "attribute " + name + "=\"" + std::string(first, last) + "\" is no count";
    }
    if (value > limit) {
      return "attribute " + name + "=\"" + std::string(first, last) +
             "\" exceeds what a file of " + std::to_string(limit) + " bytes can hold";
    }
  }
  return std::nullopt;
}

/// Nesting depth of JSON arrays and objects outside strings.
int jsonNesting(const char* first, const char* last) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (const char* c = first; c != last; ++c) {
    if (in_string) {
      if (*c == '\\' && c + 1 != last) ++c;
      else if (*c == '"') in_string = false;
    } else if (*c == '"') {
      in_string = true;
    } else if (*c == '[' || *c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (*c == ']' || *c == '}') {
      --depth;
    }
  }
  return deepest;
}

/// Integers in the text of `node` (a <p> or <vcount>), or nullopt if a token is none.
std::optional<std::vector<std::uint64_t>> integers(xmlNode* node) {
  xmlChar* content = xmlNodeGetContent(node);
  const std::string text = content == nullptr ? std::string() : reinterpret_cast<const char*>(content);
  xmlFree(content);
  std::vector<std::uint64_t> values;
  const char* c = text.data();
  const char* end = text.data() + text.size();
  while (true) {
    while (c != end && std::isspace(static_cast<unsigned char>(*c))) ++c;
    if (c == end) return values;
    std::uint64_t value = 0;
    const auto [next, error] = std::from_chars(c, end, value);
    if (error != std::errc() || (next != end && !std::isspace(static_cast<unsigned char>(*next)))) {
      return std::nullopt;
    }
    values.push_back(value);
    c = next;
  }
}

std::string name(xmlNode* node) { return reinterpret_cast<const char*>(node->name); }

/// The attribute's text, or nullopt when the element has none.
std::optional<std::string> property(xmlNode* node, const char* key) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(key));
  if (value == nullptr) return std::nullopt;
  std::string text = reinterpret_cast<const char*>(value);
  xmlFree(value);
  return text;
}

/// A non-negative integer attribute (`fallback` when absent), or nullopt when it is no number.
std::optional<std::uint64_t> attribute(xmlNode* node, const char* key, std::uint64_t fallback = 0) {
  const std::optional<std::string> text = property(node, key);
  if (!text) return fallback;
  std::uint64_t number = 0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), number);
  if (error != std::errc() || end != text->data() + text->size()) return std::nullopt;
  return number;
}

Defect notANumber(xmlNode* node, const char* key) {
  return "<" + name(node) + "> has an attribute " + key + " that is no number";
}

/// Calls visit(element) for every element under `node`, depth first; stops at a defect.
template <typename Visit>
Defect forEachElement(xmlNode* node, Visit visit) {
  for (; node != nullptr; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    if (Defect why = visit(node)) return why;
    if (Defect why = forEachElement(node->children, visit)) return why;
  }
  return std::nullopt;
}

std::uint64_t tokenCount(xmlNode* node) {
  xmlChar* content = xmlNodeGetContent(node);
  std::uint64_t tokens = 0;
  bool in_token = false;
  for (const xmlChar* c = content; c != nullptr && *c != 0; ++c) {
    const bool space = std::isspace(*c) != 0;
    tokens += !space && !in_token;
    in_token = !space;
  }
  xmlFree(content);
  return tokens;
}

/// Every data array (<float_array>, <int_array>, ...) holds as many values as its count says,
/// and every <accessor> reads within the array it names: assimp 5.2 dereferences what an
/// accessor points at without looking.
Defect sourcesDefect(xmlNode* root) {
  std::map<std::string, std::uint64_t> array_values;
  Defect why = forEachElement(root, [&](xmlNode* node) -> Defect {
    const std::string element = name(node);
    if (element.size() < 6 || element.compare(element.size() - 6, 6, "_array") != 0) return std::nullopt;
    const std::optional<std::uint64_t> count = attribute(node, "count", ~std::uint64_t{0});
    if (!count || *count != tokenCount(node)) {
      return "<" + element + "> does not hold as many values as its count says";
    }
    if (const std::optional<std::string> id = property(node, "id")) array_values[*id] = *count;
    return std::nullopt;
  });
  if (why) return why;
  return forEachElement(root, [&](xmlNode* node) -> Defect {
    if (name(node) != "accessor") return std::nullopt;
    const std::optional<std::string> source = property(node, "source");
    const auto array = source && !source->empty() ? array_values.find(source->substr(1)) : array_values.end();
    if (array == array_values.end()) return std::string("an <accessor> names no data array of the file");
    const std::optional<std::uint64_t> count = attribute(node, "count", ~std::uint64_t{0});
    const std::optional<std::uint64_t> stride = attribute(node, "stride", 1);
    const std::optional<std::uint64_t> offset = attribute(node, "offset", 0);
    // An absent count reads as the largest number, which no file of kMaxMeshFileBytes can hold.
    if (!count || !stride || !offset || *stride == 0 || *count > kMaxMeshFileBytes ||
        *offset > array->second) {
      return std::string("an <accessor> lacks a valid count, stride or offset");
    }
    std::uint64_t params = 0;
    for (xmlNode* child = node->children; child != nullptr; child = child->next) {
      params += child->type == XML_ELEMENT_NODE && name(child) == "param";
    }
    // Counts and strides are at most the file's size (checked before), so this cannot overflow.
    if (params > *stride || *offset + *count * *stride > array->second) {
      return "an <accessor> of '" + *source + "' reads past its " + std::to_string(array->second) + " values";
    }
    return std::nullopt;
  });
}

/// A Collada primitive list (<triangles>, <polylist>, ...) whose <p> index lists do not hold
/// what its count, <vcount> and inputs declare: assimp 5.2 reads past such a list and
/// allocates what the garbage says.
Defect primitiveDefect(xmlNode* primitive) {
  const std::string kind = name(primitive);
  const std::optional<std::uint64_t> declared = attribute(primitive, "count");
  if (!declared) return notANumber(primitive, "count");
  const std::uint64_t count = *declared;
  std::uint64_t inputs = 1;  // indices per vertex: the largest input offset + 1
  std::vector<std::vector<std::uint64_t>> lists;
  std::optional<std::vector<std::uint64_t>> vcount;
  for (xmlNode* child = primitive->children; child != nullptr; child = child->next) {
    if (child->type != XML_ELEMENT_NODE) continue;
    const std::string child_name = name(child);
    if (child_name == "input") {
      constexpr std::uint64_t kMaxOffset = 1024;  // far more inputs than any Collada writer gives
      const std::optional<std::uint64_t> offset = attribute(child, "offset");
      if (!offset) return notANumber(child, "offset");
      if (*offset > kMaxOffset) return "<" + kind + "> has an input offset beyond 1024";
      inputs = std::max(inputs, *offset + 1);
    }
    if (child_name == "ph") return "<" + kind + "> holds polygons with holes (<ph>), which limbic does not read";
    if (child_name != "p" && child_name != "vcount") continue;
    std::optional<std::vector<std::uint64_t>> values = integers(child);
    if (!values) return "<" + kind + "> has a <" + child_name + "> that is not a list of indices";
    if (child_name == "vcount") vcount = std::move(values);
    else lists.push_back(std::move(*values));
  }
  std::uint64_t indices = 0;
  for (const auto& list : lists) indices += list.size();
  const auto mismatch = [&](std::uint64_t expected) -> Defect {
    if (indices == expected) return std::nullopt;
    return "<" + kind + " count=\"" + std::to_string(count) + "\"> needs " +
           std::to_string(expected) + " indices in <p>, has " + std::to_string(indices);
  };
  if (kind == "triangles") return mismatch(3 * count * inputs);
  if (kind == "lines") return mismatch(2 * count * inputs);
  if (kind == "polylist") {
    if (!vcount || vcount->size() != count) return "<polylist> needs one <vcount> entry per polygon";
    std::uint64_t corners = 0;
    for (const std::uint64_t v : *vcount) corners += std::min<std::uint64_t>(v, std::uint64_t{1} << 32);
    return mismatch(corners * inputs);
  }
  // <polygons>, <trifans>, <tristrips>, <linestrips>: one <p> per primitive.
  if (lists.size() != count) return "<" + kind + "> needs one <p> per primitive";
  for (const auto& list : lists) {
    if (list.size() % inputs != 0) return "<" + kind + "> has a <p> that is no whole number of vertices";
  }
  return std::nullopt;
}

/// Walks the element tree (its depth is bounded by kMaxNesting before this runs).
Defect primitivesDefect(xmlNode* node) {
  static const char* const kPrimitives[] = {"triangles", "polylist", "polygons", "trifans",
                                            "tristrips", "lines", "linestrips"};
  for (; node != nullptr; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    const std::string element = name(node);
    const bool primitive = std::any_of(std::begin(kPrimitives), std::end(kPrimitives),
                                       [&element](const char* k) { return element == k; });
    if (primitive) {
      if (Defect why = primitiveDefect(node)) return why;
    } else if (Defect why = primitivesDefect(node->children)) {
      return why;
    }
  }
  return std::nullopt;
}

/// Every <node> element of the document by its id (nodes without an id have no name to be
/// instanced by), and every <node> in document order.
void collectNodes(xmlNode* node, std::map<std::string, xmlNode*>& by_id, std::vector<xmlNode*>& all) {
  for (; node != nullptr; node = node->next) {
    if (node->type != XML_ELEMENT_NODE) continue;
    if (name(node) == "node") {
      all.push_back(node);
      xmlChar* id = xmlGetProp(node, reinterpret_cast<const xmlChar*>("id"));
      if (id != nullptr) by_id.emplace(reinterpret_cast<const char*>(id), node);
      xmlFree(id);
    }
    collectNodes(node->children, by_id, all);
  }
}

/// The nodes a <node> places: its child <node>s and the ones its <instance_node>s name.
std::vector<xmlNode*> placedNodes(xmlNode* node, const std::map<std::string, xmlNode*>& by_id) {
  std::vector<xmlNode*> placed;
  for (xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (child->type != XML_ELEMENT_NODE) continue;
    if (name(child) == "node") placed.push_back(child);
    if (name(child) != "instance_node") continue;
    xmlChar* url = xmlGetProp(child, reinterpret_cast<const xmlChar*>("url"));
    const std::string target = url == nullptr ? std::string() : reinterpret_cast<const char*>(url);
    xmlFree(url);
    const auto it = target.empty() ? by_id.end() : by_id.find(target.substr(1));
    if (it != by_id.end()) placed.push_back(it->second);
  }
  return placed;
}

std::uint64_t geometryInstances(xmlNode* node) {
  std::uint64_t count = 0;
  for (xmlNode* child = node->children; child != nullptr; child = child->next) {
    count += child->type == XML_ELEMENT_NODE && name(child) == "instance_geometry";
  }
  return count;
}

/// Nodes must form no cycle through <instance_node> (assimp follows them recursively, without
/// end) and place at most kMaxPlacedGeometries geometries in all (each instance is copied).
/// An iterative depth-first walk: a node is finished once every node it places is.
Defect nodeGraphDefect(xmlNode* root) {
  constexpr std::uint64_t kMaxPlacedGeometries = std::uint64_t{1} << 20;
  std::map<std::string, xmlNode*> by_id;
  std::vector<xmlNode*> all;
  collectNodes(root, by_id, all);
  std::map<xmlNode*, std::uint64_t> placed_geometries;  // finished nodes
  std::map<xmlNode*, bool> on_path;
  for (xmlNode* start : all) {
    std::vector<std::pair<xmlNode*, bool>> stack = {{start, false}};
    while (!stack.empty()) {
      auto [node, expanded] = stack.back();
      stack.pop_back();
      if (placed_geometries.count(node) > 0) continue;
      const std::vector<xmlNode*> placed = placedNodes(node, by_id);
      if (expanded) {
        std::uint64_t total = geometryInstances(node);
        for (xmlNode* p : placed) total = std::min(total + placed_geometries[p], kMaxPlacedGeometries + 1);
        if (total > kMaxPlacedGeometries) return "the nodes place more than 2^20 geometries";
        placed_geometries[node] = total;
        on_path[node] = false;
        continue;
      }
      if (on_path[node]) return std::string("a node instances itself through <instance_node>");
      on_path[node] = true;
      stack.push_back({node, true});
      for (xmlNode* p : placed) {
        if (on_path[p]) return std::string("a node instances itself through <instance_node>");
        if (placed_geometries.count(p) == 0) stack.push_back({p, false});
      }
    }
  }
  return std::nullopt;
}

/// While alive, libxml2's messages on this thread (some, such as encoding errors, ignore
/// XML_PARSE_NOERROR) go nowhere; the handlers before it are restored after it.
class SilentXmlErrors {
 public:
  SilentXmlErrors()
      : generic_(xmlGenericError), generic_context_(xmlGenericErrorContext),
        structured_(xmlStructuredError), structured_context_(xmlStructuredErrorContext) {
    xmlSetGenericErrorFunc(nullptr, &ignoreMessage);
    xmlSetStructuredErrorFunc(nullptr, &ignoreError);
  }
  ~SilentXmlErrors() {
    xmlSetGenericErrorFunc(generic_context_, generic_);
    xmlSetStructuredErrorFunc(structured_context_, structured_);
  }
  SilentXmlErrors(const SilentXmlErrors&) = delete;
  SilentXmlErrors& operator=(const SilentXmlErrors&) = delete;

 private:
  static void ignoreMessage(void*, const char*, ...) {}
  static void ignoreError(void*, xmlErrorPtr) {}
  xmlGenericErrorFunc generic_;
  void* generic_context_;
  xmlStructuredErrorFunc structured_;
  void* structured_context_;
};

/// Parses the document with libxml2 (no network, no entity substitution, no messages) and
/// checks its primitive lists. A DTD is refused: assimp's XML parser does not read one, so
/// the two parsers could disagree on what the document holds.
Defect colladaDocumentDefect(const std::string& text, const std::string& path) {
  constexpr int kOptions = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;
  const SilentXmlErrors silent;
  const std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), path.c_str(), nullptr, kOptions),
      &xmlFreeDoc);
  if (!doc) return std::string("malformed XML");
  if (doc->intSubset != nullptr) return std::string("the document has a DTD, which limbic does not read");
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr || name(root) != "COLLADA") return std::string("the root element is not COLLADA");
  if (Defect why = sourcesDefect(root->children)) return why;
  if (Defect why = primitivesDefect(root->children)) return why;
  return nodeGraphDefect(root->children);
}

}  // namespace

std::optional<std::string> daeDefect(const std::string& path) {
  if (Defect why = tooLarge(path)) return why;
  const std::string text = readWhole(path);
  const std::size_t start = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (start == std::string::npos || text[start] != '<' || text.find("<COLLADA") == std::string::npos) {
    return std::string("no XML document with a COLLADA element");
  }
  if (xmlNesting(text) > kMaxNesting) {
    return "elements nested deeper than " + std::to_string(kMaxNesting);
  }
  for (const char* key : {"count", "stride"}) {
    if (Defect why = attributeDefect(text, key, text.size())) return why;
  }
  return colladaDocumentDefect(text, path);
}

namespace {

/// The glTF document's checks, in the order a reader meets its arrays.
class GltfChecker {
 public:
  GltfChecker(const json& doc, fs::path folder, std::optional<std::uint64_t> bin_length)
      : doc_(doc), folder_(std::move(folder)), bin_length_(bin_length) {}

  Defect check() {
    if (!doc_.is_object()) return std::string("the glTF JSON is no object");
    const json* asset = member(doc_, "asset");
    if (asset == nullptr || !asset->is_object() || !asset->contains("version") ||
        !(*asset)["version"].is_string() || (*asset)["version"].get<std::string>().rfind("2.", 0) != 0) {
      return std::string("no asset.version \"2.x\": not a glTF 2.0 file");
    }
    if (const json* required = member(doc_, "extensionsRequired");
        required != nullptr && !(required->is_array() && required->empty())) {
      return "requires extensions " + required->dump() + ", which limbic does not read";
    }
    for (auto step : {&GltfChecker::buffers, &GltfChecker::bufferViews, &GltfChecker::accessors,
                      &GltfChecker::meshes, &GltfChecker::nodes, &GltfChecker::scenes}) {
      if (Defect why = (this->*step)()) return why;
    }
    return std::nullopt;
  }

 private:
  static const json* member(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  /// The top-level array `key` (empty if absent), or a defect if it is no array of objects.
  Defect list(const char* key, std::vector<const json*>& items) const {
    const json* array = member(doc_, key);
    if (array == nullptr) return std::nullopt;
    if (!array->is_array()) return std::string("'") + key + "' is no array";
    for (const json& item : *array) {
      if (!item.is_object()) return std::string("an entry of '") + key + "' is no object";
      items.push_back(&item);
    }
    return std::nullopt;
  }

  /// Reads the optional unsigned integer `key` of `object` into `value` (kept if absent).
  static Defect natural(const json& object, const char* key, const std::string& where,
                        std::uint64_t& value, bool required = false) {
    const json* field = member(object, key);
    if (field == nullptr) {
      return required ? std::optional<std::string>(where + "." + key + " is missing") : std::nullopt;
    }
    if (!field->is_number_unsigned()) return where + "." + key + " is no non-negative integer";
    value = field->get<std::uint64_t>();
    return std::nullopt;
  }

  /// An index field that must point into an array of `size` entries.
  static Defect index(const json& object, const char* key, const std::string& where,
                      std::size_t size, bool required = false) {
    std::uint64_t value = size;
    if (Defect why = natural(object, key, where, value, required)) return why;
    if (member(object, key) != nullptr && value >= size) {
      return where + "." + key + " = " + std::to_string(value) + " is out of range (" +
             std::to_string(size) + " entries)";
    }
    return std::nullopt;
  }

  Defect buffers() {
    std::vector<const json*> items;
    if (Defect why = list("buffers", items)) return why;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = "buffers[" + std::to_string(i) + "]";
      std::uint64_t length = 0;
      if (Defect why = natural(*items[i], "byteLength", where, length, true)) return why;
      if (length > kMaxMeshFileBytes) return where + " declares more bytes than limbic reads";
      total_bytes_ += length;
      if (total_bytes_ > kMaxMeshFileBytes) return "the buffers declare more bytes than limbic reads";
      std::uint64_t available = 0;
      if (Defect why = bufferBytes(*items[i], i, where, available)) return why;
      if (available < length) {
        return where + " holds " + std::to_string(available) + " bytes but declares " +
               std::to_string(length);
      }
      buffer_lengths_.push_back(length);
    }
    return std::nullopt;
  }

  /// Bytes a buffer's data holds: a GLB's binary chunk, a base64 data URI, or a file in the
  /// glTF file's folder.
  Defect bufferBytes(const json& buffer, std::size_t i, const std::string& where,
                     std::uint64_t& bytes) const {
    const json* uri = member(buffer, "uri");
    if (uri == nullptr) {
      if (i != 0 || !bin_length_) return where + " has no uri and no GLB binary chunk to refer to";
      bytes = *bin_length_;
      return std::nullopt;
    }
    if (!uri->is_string()) return where + ".uri is no string";
    const std::string text = uri->get<std::string>();
    if (text.rfind("data:", 0) == 0) return dataUriBytes(text, where, bytes);
    return externalBufferBytes(text, where, bytes);
  }

  static Defect dataUriBytes(const std::string& uri, const std::string& where,
                             std::uint64_t& bytes) {
    const std::size_t comma = uri.find(',');
    const std::string kBase64 = ";base64";
    if (comma == std::string::npos || comma < 5 + kBase64.size() ||
        uri.compare(comma - kBase64.size(), kBase64.size(), kBase64) != 0) {
      return where + ".uri is a data URI that is not base64";
    }
    const std::size_t padding_at = uri.find('=', comma + 1);
    const std::size_t digits = std::min(padding_at, uri.size()) - comma - 1;
    const bool valid = std::all_of(uri.begin() + comma + 1, uri.begin() + comma + 1 + digits, [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
    });
    const std::size_t padding = uri.size() - comma - 1 - digits;
    if (!valid || padding > 2 || uri.find_first_not_of('=', comma + 1 + digits) != std::string::npos) {
      return where + ".uri holds a character that is no base64 digit";
    }
    bytes = digits * 3 / 4;  // what the digits encode; padding adds nothing
    return std::nullopt;
  }

  Defect externalBufferBytes(const std::string& uri, const std::string& where,
                             std::uint64_t& bytes) const {
    // A plain relative path below the folder: no scheme, no escapes, no way up or out.
    const fs::path relative(uri);
    const bool plain = !uri.empty() && uri.find_first_of(":%\\") == std::string::npos &&
                       relative.is_relative() &&
                       std::none_of(relative.begin(), relative.end(),
                                    [](const fs::path& part) { return part == ".."; });
    if (!plain) return where + ".uri '" + uri + "' is not a file in the glTF file's folder";
    std::error_code error;
    const fs::path file = folder_ / relative;
    const fs::path real = fs::weakly_canonical(file, error);
    const fs::path real_folder = fs::weakly_canonical(folder_, error);
    const auto folder_end =
        std::mismatch(real_folder.begin(), real_folder.end(), real.begin(), real.end()).first;
    if (error || folder_end != real_folder.end()) {
      return where + ".uri '" + uri + "' leads outside the glTF file's folder";
    }
    if (!fs::is_regular_file(real, error)) return where + ".uri '" + uri + "': no such file";
    bytes = fs::file_size(real, error);
    if (error) return where + ".uri '" + uri + "': " + error.message();
    return std::nullopt;
  }

  Defect bufferViews() {
    std::vector<const json*> items;
    if (Defect why = list("bufferViews", items)) return why;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = "bufferViews[" + std::to_string(i) + "]";
      const json& view = *items[i];
      std::uint64_t buffer = 0, offset = 0, length = 0, stride = 0;
      if (Defect why = index(view, "buffer", where, buffer_lengths_.size(), true)) return why;
      if (Defect why = natural(view, "buffer", where, buffer)) return why;
      if (Defect why = natural(view, "byteOffset", where, offset)) return why;
      if (Defect why = natural(view, "byteLength", where, length, true)) return why;
      if (Defect why = natural(view, "byteStride", where, stride)) return why;
      if (offset > buffer_lengths_[buffer] || length > buffer_lengths_[buffer] - offset) {
        return where + " reaches past the end of buffer " + std::to_string(buffer);
      }
      if (member(view, "byteStride") != nullptr && (stride < 4 || stride > 252)) {
        return where + ".byteStride must lie in 4..252";
      }
      views_.push_back({length, stride});
    }
    return std::nullopt;
  }

  /// Bytes of one element of an accessor, or 0 for an unknown component or element type.
  static std::uint64_t elementBytes(const json& accessor) {
    static const std::map<std::uint64_t, std::uint64_t> kComponentBytes = {
        {5120, 1}, {5121, 1}, {5122, 2}, {5123, 2}, {5125, 4}, {5126, 4}};
    static const std::map<std::string, std::uint64_t> kComponents = {
        {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}};
    const json* component = member(accessor, "componentType");
    const json* type = member(accessor, "type");
    if (component == nullptr || !component->is_number_unsigned() || type == nullptr ||
        !type->is_string()) {
      return 0;
    }
    const auto c = kComponentBytes.find(component->get<std::uint64_t>());
    const auto t = kComponents.find(type->get<std::string>());
    return c == kComponentBytes.end() || t == kComponents.end() ? 0 : c->second * t->second;
  }

  Defect accessors() {
    std::vector<const json*> items;
    if (Defect why = list("accessors", items)) return why;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = "accessors[" + std::to_string(i) + "]";
      const json& accessor = *items[i];
      if (member(accessor, "sparse") != nullptr) return where + " is sparse, which limbic does not read";
      std::uint64_t view = 0, offset = 0, count = 0;
      if (Defect why = index(accessor, "bufferView", where, views_.size(), true)) return why;
      if (Defect why = natural(accessor, "bufferView", where, view)) return why;
      if (Defect why = natural(accessor, "byteOffset", where, offset)) return why;
      if (Defect why = natural(accessor, "count", where, count, true)) return why;
      const std::uint64_t element = elementBytes(accessor);
      if (element == 0) return where + " has an unknown componentType or type";
      if (count == 0 || count > kMaxAccessorCount) {
        return where + ".count must lie in 1.." + std::to_string(kMaxAccessorCount);
      }
      const std::uint64_t stride = views_[view].stride > 0 ? views_[view].stride : element;
      if (offset > views_[view].length ||
          (count - 1) * stride + element > views_[view].length - offset) {
        return where + " reaches past the end of buffer view " + std::to_string(view);
      }
      accessors_.push_back(&accessor);
    }
    return std::nullopt;
  }

  /// An accessor index `key` of a primitive that must be of `type` with one of `components`.
  Defect typedAccessor(const json& object, const char* key, const std::string& where,
                       const char* type, std::initializer_list<std::uint64_t> components) const {
    if (Defect why = index(object, key, where, accessors_.size())) return why;
    const json* field = member(object, key);
    if (field == nullptr) return std::nullopt;
    const json& accessor = *accessors_[field->get<std::uint64_t>()];
    const std::uint64_t component = accessor["componentType"].get<std::uint64_t>();
    if (accessor["type"] != type ||
        std::find(components.begin(), components.end(), component) == components.end()) {
      return where + "." + key + " refers to an accessor of the wrong type";
    }
    return std::nullopt;
  }

  Defect primitive(const json& primitive, const std::string& where) const {
    const json* attributes = member(primitive, "attributes");
    if (attributes == nullptr || !attributes->is_object() || !attributes->contains("POSITION")) {
      return where + " has no POSITION attribute";
    }
    for (const auto& [name, value] : attributes->items()) {
      if (Defect why = index(*attributes, name.c_str(), where + ".attributes", accessors_.size(), true)) {
        return why;
      }
    }
    if (Defect why = typedAccessor(*attributes, "POSITION", where + ".attributes", "VEC3", {5126})) {
      return why;
    }
    if (Defect why = typedAccessor(primitive, "indices", where, "SCALAR", {5121, 5123, 5125})) {
      return why;
    }
    if (member(primitive, "targets") != nullptr) return where + " has morph targets, which limbic does not read";
    std::uint64_t mode = 4;
    if (Defect why = natural(primitive, "mode", where, mode)) return why;
    if (mode > 6) return where + ".mode must lie in 0..6";
    return std::nullopt;
  }

  Defect meshes() {
    std::vector<const json*> items;
    if (Defect why = list("meshes", items)) return why;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = "meshes[" + std::to_string(i) + "]";
      std::uint64_t vertices = 0;
      const json* primitives = member(*items[i], "primitives");
      if (primitives == nullptr || !primitives->is_array() || primitives->empty()) {
        return where + " has no primitives";
      }
      for (std::size_t p = 0; p < primitives->size(); ++p) {
        const json& entry = (*primitives)[p];
        const std::string at = where + ".primitives[" + std::to_string(p) + "]";
        if (!entry.is_object()) return at + " is no object";
        if (Defect why = primitive(entry, at)) return why;
        vertices += (*accessors_[entry["attributes"]["POSITION"].get<std::size_t>()])["count"].get<std::uint64_t>();
      }
      mesh_vertices_.push_back(vertices);
    }
    mesh_count_ = items.size();
    return std::nullopt;
  }

  /// Nodes form a forest: every child index in range, no node the child of two, no cycle
  /// (assimp walks the graph recursively).
  Defect nodes() {
    std::vector<const json*> items;
    if (Defect why = list("nodes", items)) return why;
    node_count_ = items.size();
    std::vector<std::int64_t> parent(items.size(), -1);
    std::uint64_t placed = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string where = "nodes[" + std::to_string(i) + "]";
      if (Defect why = index(*items[i], "mesh", where, mesh_count_)) return why;
      if (const json* mesh = member(*items[i], "mesh")) placed += mesh_vertices_[mesh->get<std::size_t>()];
      if (placed > kMaxPlacedVertices) {
        return "the nodes place more than " + std::to_string(kMaxPlacedVertices) + " vertices";
      }
      const json* children = member(*items[i], "children");
      if (children == nullptr) continue;
      if (!children->is_array()) return where + ".children is no array";
      for (const json& child : *children) {
        if (!child.is_number_unsigned() || child.get<std::uint64_t>() >= items.size()) {
          return where + ".children holds an index out of range";
        }
        std::int64_t& p = parent[child.get<std::size_t>()];
        if (p >= 0) return where + ".children: node " + child.dump() + " has two parents";
        p = static_cast<std::int64_t>(i);
      }
    }
    return cycleDefect(parent);
  }

  /// With one parent each, a cycle is a walk up that meets itself: each walk stops at a root
  /// or at a node an earlier walk cleared, so every node is walked once.
  static Defect cycleDefect(const std::vector<std::int64_t>& parent) {
    enum : char { kUnseen, kOnWalk, kCleared };
    std::vector<char> state(parent.size(), kUnseen);
    for (std::size_t i = 0; i < parent.size(); ++i) {
      std::int64_t up = static_cast<std::int64_t>(i);
      for (; up >= 0 && state[up] == kUnseen; up = parent[up]) state[up] = kOnWalk;
      if (up >= 0 && state[up] == kOnWalk) return "nodes[" + std::to_string(up) + "] is its own ancestor";
      for (up = static_cast<std::int64_t>(i); up >= 0 && state[up] == kOnWalk; up = parent[up]) {
        state[up] = kCleared;
      }
    }
    return std::nullopt;
  }

  Defect scenes() {
    std::vector<const json*> items;
    if (Defect why = list("scenes", items)) return why;
    if (Defect why = index(doc_, "scene", "(top level)", items.size())) return why;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const json* roots = member(*items[i], "nodes");
      if (roots == nullptr) continue;
      const bool valid = roots->is_array() && std::all_of(roots->begin(), roots->end(), [&](const json& n) {
        return n.is_number_unsigned() && n.get<std::uint64_t>() < node_count_;
      });
      if (!valid) return "scenes[" + std::to_string(i) + "].nodes holds an index out of range";
    }
    return std::nullopt;
  }

  struct View {
    std::uint64_t length = 0;
    std::uint64_t stride = 0;  ///< 0: tightly packed
  };

  const json& doc_;
  fs::path folder_;
  std::optional<std::uint64_t> bin_length_;
  std::vector<std::uint64_t> buffer_lengths_;
  std::uint64_t total_bytes_ = 0;
  std::vector<View> views_;
  std::vector<const json*> accessors_;
  std::size_t mesh_count_ = 0;
  std::vector<std::uint64_t> mesh_vertices_;  ///< POSITION elements of each mesh
  std::size_t node_count_ = 0;
};

Defect gltfJsonDefect(const char* first, const char* last, const std::string& path,
                      std::optional<std::uint64_t> bin_length) {
  if (jsonNesting(first, last) > kMaxNesting) {
    return "JSON nested deeper than " + std::to_string(kMaxNesting);
  }
  const json doc = json::parse(first, last, nullptr, false);
  if (doc.is_discarded()) return std::string("the glTF JSON is malformed");
  const fs::path folder = fs::path(path).parent_path();
  return GltfChecker(doc, folder.empty() ? fs::path(".") : folder, bin_length).check();
}

std::uint32_t littleEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) value = (value << 8) | static_cast<unsigned char>(bytes[at + k]);
  return value;
}

}  // namespace

std::optional<std::string> gltfDefect(const std::string& path) {
  if (Defect why = tooLarge(path)) return why;
  const std::string text = readWhole(path);
  return gltfJsonDefect(text.data(), text.data() + text.size(), path, std::nullopt);
}

std::optional<std::string> glbDefect(const std::string& path) {
  if (Defect why = tooLarge(path)) return why;
  const std::string bytes = readWhole(path);
  // Header (magic, version, length), then a JSON chunk and an optional binary chunk, each
  // prefixed by its length and type.
  constexpr std::uint32_t kMagic = 0x46546C67, kJson = 0x4E4F534A, kBin = 0x004E4942;
  if (bytes.size() < 20 || littleEndian32(bytes, 0) != kMagic || littleEndian32(bytes, 4) != 2) {
    return std::string("no GLB 2 header");
  }
  if (littleEndian32(bytes, 8) != bytes.size()) return std::string("the GLB header's length is not the file's");
  const std::uint64_t json_length = littleEndian32(bytes, 12);
  if (littleEndian32(bytes, 16) != kJson || json_length > bytes.size() - 20) {
    return std::string("the GLB has no whole JSON chunk first");
  }
  std::optional<std::uint64_t> bin_length;
  const std::uint64_t bin_at = 20 + json_length;
  if (bin_at < bytes.size()) {
    if (bytes.size() - bin_at < 8 || littleEndian32(bytes, bin_at + 4) != kBin ||
        littleEndian32(bytes, bin_at) > bytes.size() - bin_at - 8) {
      return std::string("the GLB's second chunk is no whole binary chunk");
    }
    bin_length = littleEndian32(bytes, bin_at);
  }
  return gltfJsonDefect(bytes.data() + 20, bytes.data() + bin_at, path, bin_length);
}

}  // namespace limbic
