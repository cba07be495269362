// The room's geometry: defaults from the --room help text, and the usage errors.
#include "room/room_geometry.hpp"

#include <gtest/gtest.h>

namespace vitrail {
namespace {

TEST(RoomGeometry, DefaultsFollowTheHelpText) {
  RoomParams p; // sill 1 m
  const auto a = resolve_room(p, 1.0, 1.0);
  ASSERT_TRUE(a.ok()) << a.error().what();
  EXPECT_DOUBLE_EQ(a->width_m, 4.0);  // max(4, 3w)
  EXPECT_DOUBLE_EQ(a->depth_m, 6.0);  // max(6, 3(sill+h))
  EXPECT_DOUBLE_EQ(a->height_m, 2.6); // sill + h + max(0.6, 0.3h)
  EXPECT_DOUBLE_EQ(a->floor_y(), -1.5);
  EXPECT_DOUBLE_EQ(a->ceiling_y(), 1.1);

  const auto b = resolve_room(p, 2.0, 3.0);
  ASSERT_TRUE(b.ok());
  EXPECT_DOUBLE_EQ(b->width_m, 6.0);
  EXPECT_DOUBLE_EQ(b->depth_m, 12.0);
  EXPECT_NEAR(b->height_m, 4.9, 1e-12);
  EXPECT_DOUBLE_EQ(b->floor_y(), -2.5);

  p.sill_height_m = 0;
  const auto c = resolve_room(p, 0.5, 0.4);
  ASSERT_TRUE(c.ok());
  EXPECT_DOUBLE_EQ(c->width_m, 4.0);
  EXPECT_DOUBLE_EQ(c->depth_m, 6.0);
  EXPECT_NEAR(c->height_m, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(c->floor_y(), -0.2);
}

TEST(RoomGeometry, GivenRoomIsUsedAsIs) {
  RoomParams p;
  p.sill_height_m = 0.8;
  p.room = Vec3{5, 7, 3};
  const auto g = resolve_room(p, 1.2, 1.5);
  ASSERT_TRUE(g.ok());
  EXPECT_DOUBLE_EQ(g->width_m, 5);
  EXPECT_DOUBLE_EQ(g->depth_m, 7);
  EXPECT_DOUBLE_EQ(g->height_m, 3);
  EXPECT_DOUBLE_EQ(g->sill_m, 0.8);
  EXPECT_DOUBLE_EQ(g->floor_y(), -1.55);
  EXPECT_TRUE(g->contains({0, 0, 1}));
  EXPECT_FALSE(g->contains({0, 0, -0.1}));
  EXPECT_FALSE(g->contains({2.6, 0, 1}));
  EXPECT_FALSE(g->contains({0, -1.6, 1}));
  EXPECT_DOUBLE_EQ(g->total_area(), 2 * (35 + 15 + 21));
}

TEST(RoomGeometry, WindowMustFitInItsWall) {
  RoomParams p;
  p.room = Vec3{0.8, 6, 3};
  auto r = resolve_room(p, 1.0, 1.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::usage);
  EXPECT_EQ(r.error().subject, "--room");
  EXPECT_NE(r.error().message.find("width"), std::string::npos) << r.error().message;

  p.room = Vec3{4, 6, 1.8}; // sill 1 + h 1 = 2 > 1.8
  r = resolve_room(p, 1.0, 1.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::usage);
  EXPECT_EQ(r.error().subject, "--room");
  EXPECT_NE(r.error().message.find("--sill-height"), std::string::npos) << r.error().message;

  p.room = Vec3{1, 6, 2}; // exactly fits
  EXPECT_TRUE(resolve_room(p, 1.0, 1.0).ok());

  p.room.reset();
  p.sill_height_m = -1;
  r = resolve_room(p, 1.0, 1.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().subject, "--sill-height");
  p.sill_height_m = 1;
  r = resolve_room(p, 0.0, 1.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::usage);
}

} // namespace
} // namespace vitrail
