// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_config_doc: writes the key tables of docs/CONFIG.md from the declarations of
// the behavior config (config_yaml.h behaviorConfigSchema()): the text between each
// "<!-- generated: SECTION -->" and "<!-- end generated -->" line is replaced; everything else
// is kept as written.
//
//   trench_finder_config_doc docs/CONFIG.md          regenerate the file in place
//   trench_finder_config_doc --check docs/CONFIG.md  exit 1 when the file differs (a ctest)
//
// Exit: 0 done (or up to date), 1 differs (--check), 2 bad arguments or an unreadable file.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "trench_finder/config/config_yaml.h"

int main(int argc, char** argv) {
  bool check = false;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") {
      check = true;
    } else if (path.empty() && !a.empty() && a[0] != '-') {
      path = a;
    } else {
      path.clear();
      break;
    }
  }
  if (path.empty()) {
    std::fprintf(stderr, "usage: trench_finder_config_doc [--check] docs/CONFIG.md\n");
    return 2;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "trench_finder_config_doc: %s: cannot open file\n", path.c_str());
    return 2;
  }
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  std::string generated;
  std::string error;
  if (!trench_finder::config::schema::fillGenerated(
          text.str(), &trench_finder::config::behaviorConfigDocTable, &generated, &error)) {
    std::fprintf(stderr, "trench_finder_config_doc: %s: %s\n", path.c_str(), error.c_str());
    return 2;
  }
  if (check) {
    if (generated == text.str()) return 0;
    std::fprintf(stderr,
                 "trench_finder_config_doc: %s differs from the key declarations "
                 "(src/config/config_loader.cc makeSchema()); regenerate it with\n"
                 "  build/default/trench_finder_config_doc docs/CONFIG.md\n",
                 path.c_str());
    return 1;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << generated;
  if (!out) {
    std::fprintf(stderr, "trench_finder_config_doc: %s: cannot write file\n", path.c_str());
    return 2;
  }
  return 0;
}
