#pragma once
// The folder browser of File → Open: the subfolders of one folder, those a
// run folder (steps.bin and macro.csv, what `femxdem run` writes) marked,
// its parent to go up, and, in the dialog, a list to click through
// (desktop and browser alike; no file-dialog library). The listing is plain
// data, tested without a window.
#include <string>
#include <vector>

#include "event_log.hpp"

namespace femxdem::explorer {

struct FolderEntry {
  std::string name;  // the folder's name
  std::string path;  // dir / name
  bool run = false;  // a run folder: opened, not entered
};
struct FolderListing {
  std::string dir;                   // absolute, normalised
  std::string parent;                // "" at the root
  std::vector<FolderEntry> folders;  // sorted by name; hidden (".name") ones left out
  std::string error;                 // why `dir` could not be read ("" if it could)
};
FolderListing list_folder(const std::string& dir);

class FolderBrowser {
 public:
  explicit FolderBrowser(std::string start = "") : start_(std::move(start)) {}
  // Inside the Open dialog: "in DIR", "[up] ..", then the folders; a click
  // on a folder enters it, on a run folder puts its path in `path` (and
  // returns true: the dialog may open it on a second click). Logs "browse
  // dir D", and "browse entry NAME at X Y run|folder" for the GUI tests.
  bool draw(char* path, std::size_t path_size, EventLog& log);

 private:
  std::string start_;
  FolderListing listing_;
  bool listed_ = false;
  std::string logged_;  // the listing whose entries were logged
};

}  // namespace femxdem::explorer
