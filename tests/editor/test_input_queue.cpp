// Issue 33 point 2: no input is lost at slow frame rates. Each test first does what Dear ImGui 1.86's GLFW
// backend did with the events of one 300 ms frame (written into io as they come, so only the state at the
// frame's start is seen) and shows the input lost, then feeds the same events through the editor's
// InputQueue and shows them act as they would at 60 fps.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "tests/editor/ui_harness.hpp"
#include "ui/editor/input_queue.hpp"

namespace waymark {
namespace {

using editor::InputEvent;
using testing::UiHarness;

constexpr double slow_frame = 0.3;  // s

// Frames of 300 ms until the queue is empty, and one more.
void replay(UiHarness& h, editor::InputQueue& q) {
  for (int i = 0; i < 20 && !q.empty(); ++i) {
    h.with_io([&](ImGuiIO& io) { q.apply(io); });
    h.frame();
    h.t += slow_frame - 1.0 / 60.0;
  }
  h.with_io([&](ImGuiIO& io) { q.apply(io); });
  h.frame();
}

TEST(InputQueue, AQuickCtrlZWithinOneSlowFrameUndoes) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  const auto start = s.doc.project().landmarks[0].position();
  h.drag(start, start + Eigen::Vector2d(1.0, 0.0));
  ASSERT_NE(s.doc.project().landmarks[0].position(), start);

  // Without the queue: pressed and released before the frame looks, the key is never seen down.
  h.with_io([](ImGuiIO& io) {
    io.KeyCtrl = true;
    io.KeysDown[GLFW_KEY_Z] = true;
    io.KeysDown[GLFW_KEY_Z] = false;
    io.KeyCtrl = false;
  });
  h.frame();
  h.frame();
  EXPECT_NE(s.doc.project().landmarks[0].position(), start) << "the tap was lost, as it was before the queue";

  editor::InputQueue q;
  for (const auto& [key, down] : std::vector<std::pair<int, bool>>{
           {GLFW_KEY_LEFT_CONTROL, true}, {GLFW_KEY_Z, true}, {GLFW_KEY_Z, false}, {GLFW_KEY_LEFT_CONTROL, false}})
    q.push({InputEvent::Kind::key, key, down});
  replay(h, q);
  EXPECT_EQ(s.doc.project().landmarks[0].position(), start) << "the queued tap undid the drag";
  EXPECT_EQ(s.doc.undo_depth(), 0u);
}

// xdotool's "key ctrl+z" lets go of Ctrl before Z, in the same instant. When Ctrl went down a frame before Z,
// the frame that took Z's press also took Ctrl's release, and ImGui saw a plain Z: one undo of a burst lost.
TEST(InputQueue, CtrlLetGoInTheInstantZGoesDownStillUndoes) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  const auto start = s.doc.project().landmarks[0].position();
  h.drag(start, start + Eigen::Vector2d(1.0, 0.0));
  ASSERT_NE(s.doc.project().landmarks[0].position(), start);
  editor::InputQueue q;
  q.push({InputEvent::Kind::key, GLFW_KEY_LEFT_CONTROL, true});
  h.with_io([&](ImGuiIO& io) { q.apply(io); });
  h.frame();
  for (const auto& [key, down] :
       std::vector<std::pair<int, bool>>{{GLFW_KEY_Z, true}, {GLFW_KEY_LEFT_CONTROL, false}, {GLFW_KEY_Z, false}})
    q.push({InputEvent::Kind::key, key, down});
  replay(h, q);
  EXPECT_EQ(s.doc.project().landmarks[0].position(), start) << "Ctrl+Z undid the drag";
}

TEST(InputQueue, APressAndMoveWithinOneSlowFrameDragsTheMarker) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  h.frame();
  auto& s = h.app->state();
  const auto start = s.doc.project().landmarks[0].position();
  const ImVec2 at = h.screen(start);
  const ImVec2 to{at.x + 60.0f, at.y};
  h.mouse(at, false);  // the cursor rests over the marker

  // Without the queue: the press is seen where the cursor is at the frame's start, the end of the move.
  h.with_io([&](ImGuiIO& io) {
    io.MousePos = to;
    io.MouseDown[0] = true;
  });
  h.frame();
  h.with_io([](ImGuiIO& io) { io.MouseDown[0] = false; });
  h.frame();
  EXPECT_EQ(s.doc.project().landmarks[0].position(), start) << "the press missed the marker";
  if (s.doc.can_undo()) s.doc.undo();  // whatever the missed press did
  h.mouse(at, false);

  editor::InputQueue q;
  q.push({InputEvent::Kind::move, 0, false, at.x, at.y});
  q.push({InputEvent::Kind::button, 0, true});
  q.push({InputEvent::Kind::move, 0, false, at.x + 30.0f, at.y});
  q.push({InputEvent::Kind::move, 0, false, to.x, to.y});
  q.push({InputEvent::Kind::button, 0, false});
  EXPECT_EQ(q.size(), 4u) << "consecutive moves are one";
  replay(h, q);
  const auto moved = s.doc.project().landmarks[0].position();
  const double expected = 60.0 / s.canvas.view.px_per_m, tol = 2.0 / s.canvas.view.px_per_m;
  EXPECT_NEAR(moved.x() - start.x(), expected, tol);
  EXPECT_NEAR(moved.y(), start.y(), tol);
  EXPECT_EQ(s.doc.selection.kind, document::Selection::Kind::landmark) << "still selected, not deselected";
}

// xdotool's "mousemove X Y click 1" under Xvfb: the pointer arrives over a tab and clicks it within one
// frame. The queue shows the arrival a frame before the press, as a hand at 60 fps would.
TEST(InputQueue, AClickOnArrivalWithinOneSlowFrameSelectsTheTab) {
  UiHarness h;
  START_OR_SKIP(h);
  h.app->open(testing::t1);
  h.frame();
  h.frame();
  ASSERT_FALSE(h.items["tab p_MC"].empty());
  ASSERT_TRUE(h.items["p_MC tab content"].empty()) << "the a_t tab is the one shown";
  const auto r = h.items["tab p_MC"].front();
  const ImVec2 tab{0.5f * (r[0] + r[2]), 0.5f * (r[1] + r[3])};
  h.mouse({tab.x + 300.0f, tab.y - 200.0f}, false);  // the cursor rests elsewhere
  editor::InputQueue q;
  q.push({InputEvent::Kind::move, 0, false, tab.x, tab.y});
  q.push({InputEvent::Kind::button, 0, true});
  q.push({InputEvent::Kind::button, 0, false});
  replay(h, q);
  EXPECT_FALSE(h.items["p_MC tab content"].empty()) << "the click on arrival selected the p_MC tab";
}

TEST(InputQueue, EachFrameTakesEventsUntilOneWouldUndoItsChanges) {
  // Without a GL context: the queue alone, on a bare ImGui io.
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  editor::InputQueue q;
  q.push({InputEvent::Kind::key, GLFW_KEY_A, true});
  q.push({InputEvent::Kind::key, GLFW_KEY_B, true});
  q.push({InputEvent::Kind::key, GLFW_KEY_A, false});
  q.push({InputEvent::Kind::scroll, 0, false, 0.0f, 1.0f});
  q.push({InputEvent::Kind::scroll, 0, false, 0.0f, 2.0f});
  q.push({InputEvent::Kind::button, 1, true});
  q.push({InputEvent::Kind::scroll, 0, false, 0.0f, 4.0f});
  q.apply(io);  // A and B down; A's release waits
  EXPECT_TRUE(io.KeysDown[GLFW_KEY_A] && io.KeysDown[GLFW_KEY_B]);
  io.MouseWheel = 0.0f;
  q.apply(io);  // A up, both scrolls, the button; the scroll after it waits
  EXPECT_FALSE(io.KeysDown[GLFW_KEY_A]);
  EXPECT_FLOAT_EQ(io.MouseWheel, 3.0f);
  EXPECT_TRUE(io.MouseDown[1]);
  io.MouseWheel = 0.0f;
  q.apply(io);
  EXPECT_FLOAT_EQ(io.MouseWheel, 4.0f);
  EXPECT_TRUE(q.empty());
  // Focus lost with Ctrl and a button held: both come up, so no stuck Ctrl when the window comes back.
  q.push({InputEvent::Kind::key, GLFW_KEY_LEFT_CONTROL, true});
  q.apply(io);
  EXPECT_TRUE(io.KeyCtrl);
  q.push({InputEvent::Kind::unfocus});
  q.apply(io);
  EXPECT_FALSE(io.KeyCtrl);
  EXPECT_FALSE(io.MouseDown[1]);
  ImGui::DestroyContext(ctx);
}

}  // namespace
}  // namespace waymark
