#pragma once
// The widget of one row of the parameter table (core/param_table.h), chosen by its
// kind and clamped to its rule: the editor's panels list the table, not the keys.
#include "core/param_table.h"
#include "document.h"

namespace sidestep::editor {

// Parameter p of doc.scenario (of aircraft i for aircraft keys); true if it changed.
bool edit_param(Document& doc, const Param& p, std::size_t aircraft = 0);

// Every parameter of a section, in table order.
void edit_section(Document& doc, Section section, std::size_t aircraft = 0);

}  // namespace sidestep::editor
