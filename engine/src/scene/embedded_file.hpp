#pragma once
// One JSON file embedded at build time (engine/embed_scenes.cmake writes the
// generated/embedded_<dir>.inc initialisers of arrays of these).
namespace femxdem {

struct EmbeddedFile {
  const char* file;  // file name, e.g. "cgm2.json"
  const char* text;  // its contents
};

}  // namespace femxdem
