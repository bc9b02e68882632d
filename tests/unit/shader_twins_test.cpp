// Every shader include names its C++ twin (or the oracle that holds it, or says it has
// none), and every file a shader's comments name exists, with the functions named beside it.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace voltra {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = VOLTRA_SOURCE_DIR;

// The file's comments as one line of text (a reference may wrap across comment lines).
std::string commentText(const fs::path& file) {
  std::ifstream in(file);
  std::string text;
  for (std::string line; std::getline(in, line);) {
    const auto slashes = line.find("//");
    if (slashes != std::string::npos) text += line.substr(slashes + 2) + " ";
  }
  return text;
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<fs::path> shaderFiles() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "shaders")) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".glsl" || ext == ".comp" || ext == ".vert" || ext == ".frag" || ext == ".h")
      files.push_back(entry.path());
  }
  return files;
}

TEST(ShaderTwins, EveryIncludeNamesItsTwin) {
  int includes = 0;
  for (const fs::path& file : shaderFiles()) {
    if (file.extension() != ".glsl") continue;
    ++includes;
    const std::string comments = commentText(file);
    const bool named =
        comments.find("C++ twin") != std::string::npos || comments.find("Oracle:") != std::string::npos ||
        comments.find("its oracle is") != std::string::npos || comments.find("No C++ twin") != std::string::npos;
    EXPECT_TRUE(named) << file.filename() << " names no C++ twin, oracle, or that it has none";
  }
  EXPECT_GE(includes, 10);
}

TEST(ShaderTwins, EveryNamedFileExistsAndHoldsTheNamedFunctions) {
  // A repository path, and optionally "(name, Type::name: explanation, ...)" after it.
  const std::regex reference(R"(((?:engine|tests|apps|shaders)/[\w/]+\.(?:hpp|cpp|h|glsl|comp))\s*(\(([^)]*)\))?)");
  const std::regex identifier(R"(^\s*([A-Za-z_][\w:]*)\s*$)");
  int references = 0;
  for (const fs::path& file : shaderFiles()) {
    const std::string comments = commentText(file);
    for (std::sregex_iterator it(comments.begin(), comments.end(), reference), end; it != end; ++it) {
      ++references;
      const fs::path named = kSource / (*it)[1].str();
      const bool exists = fs::exists(named);
      EXPECT_TRUE(exists) << file.filename() << " names " << (*it)[1] << ", which does not exist";
      if (!exists || !(*it)[2].matched) continue;
      const std::string text = fileText(named);
      std::stringstream names((*it)[3].str());
      for (std::string item; std::getline(names, item, ',');) {
        std::smatch m;
        const std::string head = item.substr(
            0, item.find(':') == std::string::npos || item.find("::") != std::string::npos ? item.find(": ")
                                                                                           : item.find(':'));
        if (!std::regex_match(head, m, identifier)) continue;  // prose, not a name
        std::string name = m[1];
        if (const auto scope = name.rfind("::"); scope != std::string::npos) name = name.substr(scope + 2);
        EXPECT_TRUE(std::regex_search(text, std::regex("\\b" + name + "\\b")))
            << file.filename() << " names " << name << " in " << (*it)[1] << ", which does not define it";
      }
    }
  }
  EXPECT_GE(references, 15);
}

}  // namespace
}  // namespace voltra
