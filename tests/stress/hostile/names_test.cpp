// Names that files and options give to the course's settings (enum_names.hpp), and what a
// scene file may ask of a mesh's preparation (scene_prepare.hpp): a wrong name is refused
// with the list of right ones, one table serves reading and writing, and a triangle the mesh
// does not have is never touched.

#include <set>
#include <string>

#include "motor/enum_names.hpp"
#include "motor/error.hpp"
#include "motor/obj.hpp"
#include "motor/scene_prepare.hpp"
#include "test_support.hpp"

namespace {

// Every name of E read back to the value it names, each name once, and nothing else read:
// not another case, not a prefix, not the empty string.
template <class E>
void expect_one_table(const std::set<std::string>& expected) {
    std::set<std::string> seen;
    for (const motor::EnumName<E>& entry : motor::EnumNames<E>::table) {
        EXPECT_TRUE(seen.insert(std::string(entry.name)).second) << entry.name << " twice";
        EXPECT_EQ(motor::parse_enum<E>(entry.name), entry.value) << entry.name;
        EXPECT_EQ(motor::enum_name(entry.value), entry.name);
        std::string upper(entry.name);
        for (char& c : upper) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
        EXPECT_FALSE(motor::parse_enum<E>(upper).has_value()) << upper;
        EXPECT_FALSE(motor::parse_enum<E>(entry.name.substr(0, entry.name.size() - 1)).has_value());
    }
    EXPECT_EQ(seen, expected);
    EXPECT_FALSE(motor::parse_enum<E>("").has_value());
    EXPECT_EQ(motor::enum_names<E>().size(), expected.size());
}

}  // namespace

TEST(HostileNames, EachSettingHasOneTableThatReadsBackWhatItWrites) {
    expect_one_table<motor::ShadingMode>({"flat", "gouraud", "phong"});
    expect_one_table<motor::SpecularModel>({"phong", "blinn_phong"});
    expect_one_table<motor::Interpolation>({"perspective", "affine"});
    expect_one_table<motor::CullMode>({"none", "back"});
    expect_one_table<motor::Filter>({"nearest", "bilinear"});
    expect_one_table<motor::Wrap>({"repeat", "clamp"});
    expect_one_table<motor::ProjectionKind>({"perspective", "orthographic"});
    expect_one_table<motor::Normalization>({"none", "unit_radius"});
    expect_one_table<motor::NormalSource>({"area", "angle", "faces"});
    // A value no table has (a cast can make one) is named, not read past the table's end.
    EXPECT_EQ(motor::enum_name(static_cast<motor::ShadingMode>(7)), "?");
}

TEST(HostileNames, AWrongNameIsRefusedWithTheRightOnes) {
    EXPECT_EQ(motor::parse_enum_or_throw<motor::ShadingMode>("gouraud", "--shading"), motor::ShadingMode::gouraud);
    try {
        motor::parse_enum_or_throw<motor::ShadingMode>("toon", "--shading");
        ADD_FAILURE() << "accepted";
    } catch (const motor::Error& e) {
        EXPECT_STREQ(e.what(), "--shading: expected flat|gouraud|phong, got \"toon\" (not a shading mode)");
    }
    // The program's option takes its choices from the same table.
    const auto run = motor::test::run_program(MOTOR_CHAPTER_08, "--shading toon --out /tmp/never.png");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find("flat"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("gouraud"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("phong"), std::string::npos) << run.err;
}

// A listed triangle the mesh does not have is refused before any uv is changed; "none" drops
// every uv; "all" keeps every face's.
TEST(HostilePrepare, TexturedFacesOutsideTheMeshAreRefused) {
    const motor::Mesh quad = motor::parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n",
                                              "quad.obj");
    ASSERT_EQ(quad.triangles.size(), 2u);
    motor::MeshPreparation how;
    how.textured = motor::TexturedChoice::listed;
    for (const int bad : {2, -1}) {
        motor::Mesh mesh = quad;
        how.textured_list = {0, bad};
        EXPECT_THROW(motor::prepare_mesh(mesh, how), motor::Error) << bad;
        for (const motor::Triangle& t : mesh.triangles) EXPECT_TRUE(motor::carries_texture(t));
    }
    motor::Mesh listed = quad;
    how.textured_list = {1};
    motor::prepare_mesh(listed, how);
    EXPECT_FALSE(motor::carries_texture(listed.triangles[0]));
    EXPECT_TRUE(motor::carries_texture(listed.triangles[1]));
    motor::Mesh none = quad;
    how.textured = motor::TexturedChoice::none;
    motor::prepare_mesh(none, how);
    for (const motor::Triangle& t : none.triangles) EXPECT_FALSE(motor::carries_texture(t));
    motor::Mesh all = quad;
    how.textured = motor::TexturedChoice::all;
    motor::prepare_mesh(all, how);
    for (const motor::Triangle& t : all.triangles) {
        EXPECT_TRUE(motor::carries_texture(t));
        for (const motor::Corner& c : t.corners) EXPECT_GE(c.normal, 0);  // every corner got a normal
    }
}
