#include "document.h"

#include "core/scenario_io.h"

namespace sidestep::editor {

Document new_document(Scenario s, std::string path) {
  Document doc;
  doc.scenario = std::move(s);
  doc.committed = doc.scenario;
  doc.path = std::move(path);
  return doc;
}

void note_change(Document& doc) {
  doc.edit_open = true;
  ++doc.generation;
}

namespace {

void push_undo(Document& doc) {
  doc.undo.push_back({std::move(doc.committed), doc.committed_moves, doc.revision});
  if (doc.undo.size() > kMaxUndo) doc.undo.erase(doc.undo.begin());
  doc.redo.clear();
}

void swap_to(Document& doc, std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
  commit_edit(doc);
  if (from.empty()) return;
  to.push_back({doc.scenario, doc.moves, doc.revision});
  doc.scenario = std::move(from.back().scenario);
  doc.moves = std::move(from.back().moves);
  doc.revision = from.back().revision;
  from.pop_back();
  doc.committed = doc.scenario;
  doc.committed_moves = doc.moves;
  ++doc.generation;
}

}  // namespace

void commit_edit(Document& doc) {
  if (!doc.edit_open) return;
  doc.edit_open = false;
  push_undo(doc);
  doc.committed = doc.scenario;
  doc.committed_moves = doc.moves;
  doc.revision = doc.next_revision++;
}

void commit_move(Document& doc, const Perturbation& p) {
  commit_edit(doc);
  push_undo(doc);
  add_move(doc.moves, p);
  doc.committed = doc.scenario;
  doc.committed_moves = doc.moves;
  ++doc.generation;
}

bool clear_moves(Document& doc) {
  commit_edit(doc);
  if (doc.moves.empty()) return false;
  push_undo(doc);
  doc.moves.clear();
  doc.committed = doc.scenario;
  doc.committed_moves.clear();
  ++doc.generation;
  return true;
}

void undo(Document& doc) { swap_to(doc, doc.undo, doc.redo); }
void redo(Document& doc) { swap_to(doc, doc.redo, doc.undo); }
bool can_undo(const Document& doc) { return doc.edit_open || !doc.undo.empty(); }
bool can_redo(const Document& doc) { return !doc.edit_open && !doc.redo.empty(); }
bool is_dirty(const Document& doc) { return doc.edit_open || doc.revision != doc.saved_revision; }

std::string open_file(Document& doc, const std::string& path) {
  ScenarioLoad load = load_scenario_file(path);
  if (!load.ok()) return load.error;
  const std::uint64_t generation = doc.generation + 1;
  doc = new_document(std::move(load.scenario), path);
  doc.generation = generation;
  return "";
}

std::string save_file(Document& doc, const std::string& path) {
  commit_edit(doc);
  if (const std::string problem = validate_scenario(doc.scenario); !problem.empty())
    return "not saved: the scenario would not load again (" + problem + ")";
  if (std::string error = write_file_atomically(path, to_toml(doc.scenario)); !error.empty())
    return "not saved: " + error;
  doc.path = path;
  doc.saved_revision = doc.revision;
  return "";
}

}  // namespace sidestep::editor
