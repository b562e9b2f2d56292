#pragma once
// Names a user gives that become a file or folder name (probes and functions under
// postProcessing/, materials, wall patches, the case name in VTK/): only a plain name, so
// that nothing a case says can make a tool write outside the case (share/docs/reliability.md,
// "A case from someone else").
#include <string>

namespace sph {

class Dictionary;

/// Letters, digits, '_', '-' and '.'; not empty, no "..", at most 255 characters: one path
/// component that stays where it is put.
bool isPlainName(const std::string& name);

/// Why `name` is no plain name ("" when it is), for messages.
std::string plainNameProblem(const std::string& name);

/// The entry `key` of `dict` names something (`what`: "probe", "material"); throws the
/// dictionary's InputError naming file, line and key unless the key is a plain name.
void requirePlainKey(const Dictionary& dict, const std::string& key, const std::string& what);

/// As requirePlainKey, for the name given as the (word or string) value of `key`.
void requirePlainValue(const Dictionary& dict, const std::string& key, const std::string& value,
                       const std::string& what);

} // namespace sph
