#pragma once
// The scenario being edited, the file it belongs to, the aircraft moved by hand during
// the run (perturbation.h), and undo/redo as whole snapshots of both (a scenario is
// small: copying it is simpler and safer than diffs).
#include <cstdint>
#include <string>
#include <vector>

#include "core/params.h"
#include "perturbation.h"

namespace sidestep::editor {

struct Snapshot {
  Scenario scenario;
  std::vector<Perturbation> moves;
  std::uint64_t revision = 0;  // identifies the file's content for the "unsaved" check
};

struct Document {
  Scenario scenario;               // what the user sees and edits, changed in place
  std::vector<Perturbation> moves; // aircraft moved during the run (not saved in the file)
  std::string path;                // file it came from or was saved to; "" if new
  std::uint64_t revision = 0;      // revision of the last committed content
  std::uint64_t saved_revision = 0;
  std::uint64_t next_revision = 1;
  std::uint64_t generation = 0;    // bumps on every change (the live run follows it)
  bool edit_open = false;          // changed since the last commit (a drag in progress)
  Scenario committed;              // content as of the last commit: the undo target
  std::vector<Perturbation> committed_moves;
  std::vector<Snapshot> undo, redo;
};

inline constexpr std::size_t kMaxUndo = 200;

Document new_document(Scenario s, std::string path);

// Call after changing doc.scenario; the change joins the open edit.
void note_change(Document& doc);
// Close the open edit into one undo step (at the end of a drag or a slider move).
void commit_edit(Document& doc);
// Adds a move as one undo step of its own. The file's content is unchanged: not dirty.
void commit_move(Document& doc, const Perturbation& p);
// Removes every move as one undo step; false if there was none.
bool clear_moves(Document& doc);
void undo(Document& doc);
void redo(Document& doc);
bool can_undo(const Document& doc);
bool can_redo(const Document& doc);
bool is_dirty(const Document& doc);

// Replaces doc on success; on failure returns the message and leaves doc untouched.
std::string open_file(Document& doc, const std::string& path);
// Checks the scenario, writes it atomically and marks it saved; or returns why not.
std::string save_file(Document& doc, const std::string& path);

}  // namespace sidestep::editor
