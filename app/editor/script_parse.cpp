// Reading a `--script` file into frames (script.h): each command becomes the frames of
// input it takes (a click: hover, press, release; a drag: press, N moves, release).
#include <charconv>
#include <fstream>
#include <sstream>

#define GLFW_INCLUDE_NONE  // only the key codes
#include <GLFW/glfw3.h>

#include "script.h"

namespace sidestep::editor {

namespace {

struct ParseError {
  std::string what;
};

using Words = std::vector<std::string>;

Words words(const std::string& line) {
  std::istringstream in(line);
  Words out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double number(const std::string& w) {
  double v = 0.0;
  const auto res = std::from_chars(w.data(), w.data() + w.size(), v);
  if (res.ec != std::errc() || res.ptr != w.data() + w.size())
    throw ParseError{"expected a number, got '" + w + "'"};
  return v;
}

long long count(const std::string& w) {
  long long v = 0;
  const auto res = std::from_chars(w.data(), w.data() + w.size(), v);
  if (res.ec != std::errc() || res.ptr != w.data() + w.size() || v < 0)
    throw ParseError{"expected a frame count, got '" + w + "'"};
  return v;
}

int key_code(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  static constexpr struct {
    const char* name;
    int code;
  } kNamed[] = {{"space", GLFW_KEY_SPACE},   {"enter", GLFW_KEY_ENTER},
                {"escape", GLFW_KEY_ESCAPE}, {"delete", GLFW_KEY_DELETE},
                {"backspace", GLFW_KEY_BACKSPACE}, {"period", GLFW_KEY_PERIOD},
                {"tab", GLFW_KEY_TAB},     {"f1", GLFW_KEY_F1}, {"f12", GLFW_KEY_F12}};
  for (const auto& k : kNamed)
    if (name == k.name) return k.code;
  throw ParseError{"unknown key '" + name + "'"};
}

void need(const Words& w, std::size_t at_least, const char* usage) {
  if (w.size() < at_least) throw ParseError{std::string("expected: ") + usage};
}

std::string joined(const Words& w, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t k = from; k < to && k < w.size(); ++k) out += (out.empty() ? "" : " ") + w[k];
  return out;
}

constexpr const char* kPointUsage =
    "a point: world X Y | screen X Y | item NAME | aircraft N (a drag's second point also: "
    "by DX DY, or X Y)";

// A point starting at w[i]; i moves past it. An item's name runs up to `stop` (or the end).
ScriptPoint point(const Words& w, std::size_t& i, const ScriptPoint* first, const std::string& stop) {
  if (i >= w.size()) throw ParseError{std::string("expected ") + kPointUsage};
  ScriptPoint p;
  const std::string& kind = w[i];
  auto two_numbers = [&](std::size_t at) {
    if (at + 1 >= w.size()) throw ParseError{"expected two numbers after '" + kind + "'"};
    p.x = number(w[at]), p.y = number(w[at + 1]);
  };
  if (kind == "world" || kind == "screen") {
    p.coord = kind == "world" ? Coord::world : Coord::screen;
    two_numbers(i + 1);
    i += 3;
  } else if (kind == "by" && first) {
    p.coord = Coord::by;
    two_numbers(i + 1);
    i += 3;
  } else if (kind == "aircraft") {
    if (i + 1 >= w.size()) throw ParseError{"expected: aircraft N (0-based)"};
    p.coord = Coord::aircraft;
    p.aircraft = static_cast<int>(count(w[i + 1]));
    i += 2;
  } else if (kind == "item") {
    std::size_t end = i + 1;
    while (end < w.size() && w[end] != stop) ++end;
    if (end == i + 1) throw ParseError{"expected: item NAME"};
    p.coord = Coord::item;
    p.item = joined(w, i + 1, end);
    i = end;
  } else if (first && (first->coord == Coord::world || first->coord == Coord::screen)) {
    p.coord = first->coord;
    two_numbers(i);
    i += 2;
  } else {
    throw ParseError{std::string("expected ") + kPointUsage + ", got '" + kind + "'"};
  }
  return p;
}

ScriptFrame pointer_frame(const ScriptPoint& p, int button = -1) {
  ScriptFrame f;
  f.pointer.from = p;
  if (button >= 0) f.pointer.down[button] = true;
  return f;
}

int button_of(const std::string& w) {
  if (w == "right") return 1;
  if (w == "middle") return 2;
  if (w == "left") return 0;
  throw ParseError{"expected left, right or middle, got '" + w + "'"};
}

bool is_action(const std::string& verb) {
  for (const char* v : {"set", "open", "screenshot", "save", "expect", "quit", "export", "drop", "wait-for",
                        "note-mark", "scrub"})
    if (verb == v) return true;
  return false;
}

void parse_line(Words w, const std::string& where, Script& s) {
  std::vector<ScriptFrame>& f = s.frames;
  if (w[0] == "frame") {
    need(w, 3, "frame N COMMAND ...");
    const auto n = static_cast<std::size_t>(count(w[1]));
    if (f.size() < n) f.resize(n);
    w.erase(w.begin(), w.begin() + 2);
  }
  const std::string& verb = w[0];
  auto push = [&](ScriptFrame frame) { f.push_back(std::move(frame)); };
  if (verb == "click" || verb == "double-click") {
    std::size_t i = 1;
    const ScriptPoint p = point(w, i, nullptr, "");
    int b = 0;
    if (i < w.size()) b = button_of(w[i++]);
    if (i < w.size()) throw ParseError{"unexpected '" + w[i] + "' after the point"};
    push(pointer_frame(p));  // hover first, so that ImGui sees where the mouse is
    for (int k = 0; k < (verb == "click" ? 1 : 2); ++k) {
      ScriptFrame press = pointer_frame(p, b);
      press.double_click = k == 1;
      push(press);
      push(pointer_frame(p));
    }
  } else if (verb == "move") {
    std::size_t i = 1;
    const ScriptPoint p = point(w, i, nullptr, "");
    push(pointer_frame(p));
    push(pointer_frame(p));
  } else if (verb == "type") {
    need(w, 2, "type TEXT");
    ScriptFrame typed;
    typed.text = joined(w, 1, w.size());
    push(typed);
    push({});
  } else if (verb == "drag") {
    std::size_t i = 1;
    const ScriptPoint a = point(w, i, nullptr, "->");
    if (i >= w.size() || w[i] != "->") throw ParseError{"expected '->' between the two points"};
    ++i;
    const ScriptPoint b = point(w, i, &a, "");
    const long long n = i < w.size() ? count(w[i++]) : 10;
    if (n < 1) throw ParseError{"a drag needs at least one frame"};
    if (i < w.size()) throw ParseError{"unexpected '" + w[i] + "' after the drag"};
    push(pointer_frame(a));
    push(pointer_frame(a, 0));
    for (long long k = 1; k <= n; ++k) {
      ScriptFrame move = pointer_frame(a, 0);
      move.pointer.to = b;
      move.pointer.t = static_cast<double>(k) / static_cast<double>(n);
      push(move);
    }
    ScriptFrame release = pointer_frame(a);
    release.pointer.to = b;
    release.pointer.t = 1.0;
    push(release);
  } else if (verb == "wheel") {
    std::size_t i = 1;
    const ScriptPoint p = point(w, i, nullptr, "");
    if (i + 1 != w.size()) throw ParseError{"expected: wheel POINT AMOUNT"};
    push(pointer_frame(p));
    ScriptFrame turn = pointer_frame(p);
    turn.wheel = static_cast<float>(number(w[i]));
    push(turn);
  } else if (verb == "key") {
    need(w, 2, "key [ctrl+][shift+]NAME");
    ScriptFrame press;
    std::string name = w[1];
    for (bool again = true; again;) {
      again = false;
      if (name.rfind("ctrl+", 0) == 0) press.ctrl = true, name.erase(0, 5), again = true;
      if (name.rfind("shift+", 0) == 0) press.shift = true, name.erase(0, 6), again = true;
    }
    press.key = key_code(name);
    push(press);
    push({});
  } else if (verb == "wait") {
    need(w, 2, "wait FRAMES");
    f.resize(f.size() + static_cast<std::size_t>(count(w[1])));
  } else if (is_action(verb)) {
    if (verb == "set") need(w, 3, "set SECTION.KEY VALUE");
    if (verb == "open" || verb == "screenshot" || verb == "export" || verb == "drop")
      need(w, 2, (verb + " PATH").c_str());
    if (verb == "expect") need(w, 2, "expect WHAT ... (docs/editor.md)");
    if (verb == "wait-for") need(w, 2, "wait-for CONDITION [MAX_FRAMES]");
    if (verb == "note-mark") need(w, 2, "note-mark NAME");
    if (verb == "scrub") need(w, 2, "scrub SECONDS");
    ScriptFrame frame;
    frame.actions.push_back({verb, {w.begin() + 1, w.end()}, where});
    push(frame);
    push({});  // one frame for the UI to show the result
  } else {
    throw ParseError{"unknown command '" + verb + "'"};
  }
}

}  // namespace

std::string parse_script(std::string_view text, const std::string& name, Script& out) {
  out = Script{};
  std::istringstream in{std::string(text)};
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    Words w = words(line);
    if (w.empty()) continue;
    const std::string where = name + ":" + std::to_string(line_number);
    try {
      parse_line(std::move(w), where, out);
    } catch (const ParseError& e) {
      return where + ": " + e.what;
    }
  }
  return "";
}

std::string load_script(const std::string& path, Script& out) {
  std::ifstream in(path);
  if (!in) return path + ": cannot read the script";
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_script(buf.str(), path, out);
}

}  // namespace sidestep::editor
