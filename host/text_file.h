// text_file.h — reads a whole file for the scene readers, with errors that name it.
#pragma once

#include <string>

namespace eclair {

// The file's bytes. Throws SceneError "path: cannot open <what>: reason" or "path: read error".
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace eclair
