#include "script.h"

#define GLFW_INCLUDE_NONE  // only the key codes
#include <GLFW/glfw3.h>

#include <charconv>
#include <fstream>
#include <sstream>

namespace sidestep::editor {

namespace {

struct ParseError {
  std::string what;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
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

Coord coord(const std::string& w) {
  if (w == "world") return Coord::world;
  if (w == "screen") return Coord::screen;
  throw ParseError{"expected 'world' or 'screen', got '" + w + "'"};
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
                {"tab", GLFW_KEY_TAB},     {"f1", GLFW_KEY_F1}};
  for (const auto& k : kNamed)
    if (name == k.name) return k.code;
  throw ParseError{"unknown key '" + name + "'"};
}

void need(const std::vector<std::string>& w, std::size_t at_least, const char* usage) {
  if (w.size() < at_least) throw ParseError{std::string("expected: ") + usage};
}

ScriptPointer at(Coord c, double x, double y, int button = -1) {
  ScriptPointer p{c, x, y, {false, false, false}};
  if (button >= 0) p.down[button] = true;
  return p;
}

ScriptFrame pointer_frame(ScriptPointer p) {
  ScriptFrame f;
  f.pointer = p;
  return f;
}

int button_of(const std::vector<std::string>& w, std::size_t i) {
  if (w.size() <= i) return 0;
  if (w[i] == "right") return 1;
  if (w[i] == "middle") return 2;
  if (w[i] == "left") return 0;
  throw ParseError{"expected left, right or middle, got '" + w[i] + "'"};
}

void parse_line(std::vector<std::string> w, const std::string& where, Script& s) {
  std::vector<ScriptFrame>& f = s.frames;
  if (w[0] == "frame") {
    need(w, 3, "frame N COMMAND ...");
    const auto n = static_cast<std::size_t>(count(w[1]));
    if (f.size() < n) f.resize(n);
    w.erase(w.begin(), w.begin() + 2);
  }
  const std::string& verb = w[0];
  auto push = [&](ScriptFrame frame) { f.push_back(std::move(frame)); };
  if (verb == "click") {
    need(w, 4, "click world|screen X Y [left|right|middle]");
    const Coord c = coord(w[1]);
    const double x = number(w[2]), y = number(w[3]);
    const int b = button_of(w, 4);
    push(pointer_frame(at(c, x, y)));        // hover first, so that ImGui sees where the mouse is
    push(pointer_frame(at(c, x, y, b)));
    push(pointer_frame(at(c, x, y)));
  } else if (verb == "drag") {
    need(w, 7, "drag world|screen X Y -> X2 Y2 [FRAMES]");
    if (w[4] != "->") throw ParseError{"expected '->' between the two points"};
    const Coord c = coord(w[1]);
    const double x0 = number(w[2]), y0 = number(w[3]), x1 = number(w[5]), y1 = number(w[6]);
    const long long n = w.size() > 7 ? count(w[7]) : 10;
    if (n < 1) throw ParseError{"a drag needs at least one frame"};
    push(pointer_frame(at(c, x0, y0)));
    push(pointer_frame(at(c, x0, y0, 0)));
    for (long long k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(n);
      push(pointer_frame(at(c, x0 + (x1 - x0) * t, y0 + (y1 - y0) * t, 0)));
    }
    push(pointer_frame(at(c, x1, y1)));
  } else if (verb == "wheel") {
    need(w, 5, "wheel world|screen X Y AMOUNT");
    const Coord c = coord(w[1]);
    const double x = number(w[2]), y = number(w[3]);
    push(pointer_frame(at(c, x, y)));
    ScriptFrame turn = pointer_frame(at(c, x, y));
    turn.wheel = static_cast<float>(number(w[4]));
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
  } else if (verb == "set" || verb == "open" || verb == "screenshot" || verb == "save" ||
             verb == "expect" || verb == "quit" || verb == "export") {
    if (verb == "set") need(w, 3, "set SECTION.KEY VALUE");
    if (verb == "open" || verb == "screenshot" || verb == "export")
      need(w, 2, (verb + " PATH").c_str());
    if (verb == "expect") need(w, 2, "expect error TEXT | no-error | aircraft N | dirty | clean");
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
    std::vector<std::string> w = words(line);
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
