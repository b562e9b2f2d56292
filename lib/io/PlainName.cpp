#include "io/PlainName.hpp"

#include "io/Dictionary.hpp"

namespace sph {

namespace {

bool isPlainChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

} // namespace

std::string plainNameProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > 255) return "is longer than 255 characters";
  for (char c : name)
    if (!isPlainChar(c))
      return c == '/' || c == '\\' ? "holds a path separator"
                                   : "holds the character '" + std::string(1, c) + "'";
  if (name.find("..") != std::string::npos) return "holds '..'";
  if (name == ".") return "is '.'";
  return "";
}

bool isPlainName(const std::string& name) {
  return plainNameProblem(name).empty();
}

namespace {

std::string refusal(const std::string& name, const std::string& problem, const std::string& what) {
  return "the " + what + " name '" + name + "' " + problem + "; it becomes a file or folder " +
         "name, so it may hold only letters, digits and _ - . (no '..')";
}

} // namespace

void requirePlainKey(const Dictionary& dict, const std::string& key, const std::string& what) {
  const std::string problem = plainNameProblem(key);
  if (!problem.empty()) dict.error(key, refusal(key, problem, what));
}

void requirePlainValue(const Dictionary& dict, const std::string& key, const std::string& value,
                       const std::string& what) {
  const std::string problem = plainNameProblem(value);
  if (!problem.empty()) dict.error(key, refusal(value, problem, what));
}

} // namespace sph
