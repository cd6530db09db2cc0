// The ceiling with the markers as a glTF 2.0 scene (assimp's exporter) for BIM viewers. glTF is y-up in
// metres: the world's plan (x, y) becomes (x, -z) and heights go along +y. Each marker is a node of its own
// with its transform (position at its height, yaw, scale = its side) over one shared unit-square mesh, so its
// pivot is its centre; nodes are named "number id (family code)" so a viewer lists them as the plan does.
// assimp declares extensions it does not use (KHR_materials_volume, FB_ngon_encoding); they are dropped.
#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "core/base/error.hpp"
#include "core/base/input_files.hpp"
#include "core/exports/export_plan.hpp"

namespace waymark::exports::detail {
namespace {

aiVector3D to_gltf(double x, double y, double h) {
  return aiVector3D(static_cast<float>(x), static_cast<float>(h), static_cast<float>(-y));
}

// A horizontal rectangle facing down (seen from the floor), as two triangles.
aiMesh* quad(double x0, double y0, double x1, double y1, double h, unsigned material, const std::string& name) {
  auto* m = new aiMesh();
  m->mName = name;
  m->mMaterialIndex = material;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = 4;
  m->mVertices = new aiVector3D[4]{to_gltf(x0, y0, h), to_gltf(x1, y0, h), to_gltf(x1, y1, h), to_gltf(x0, y1, h)};
  m->mNormals = new aiVector3D[4];
  for (int i = 0; i < 4; ++i) m->mNormals[i] = aiVector3D(0, -1, 0);
  m->mNumFaces = 2;
  m->mFaces = new aiFace[2];
  const unsigned idx[2][3] = {{0, 2, 1}, {0, 3, 2}};  // wound to face down
  for (int f = 0; f < 2; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3]{idx[f][0], idx[f][1], idx[f][2]};
  }
  return m;
}

aiMaterial* material(const char* name, float r, float g, float b) {
  auto* mat = new aiMaterial();
  const aiString n(name);
  mat->AddProperty(&n, AI_MATKEY_NAME);
  const aiColor4D c(r, g, b, 1.0f);
  mat->AddProperty(&c, 1, AI_MATKEY_COLOR_DIFFUSE);
  mat->AddProperty(&c, 1, AI_MATKEY_BASE_COLOR);
  const int two_sided = 1;
  mat->AddProperty(&two_sided, 1, AI_MATKEY_TWOSIDED);
  return mat;
}

// Keeps in extensionsUsed only the extensions some "extensions" object of the document names.
void prune(nlohmann::json& j) {
  if (!j.contains("extensionsUsed")) return;
  std::set<std::string> named;
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& v) {
    if (v.is_object()) {
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (it.key() == "extensions" && it->is_object())
          for (auto e = it->begin(); e != it->end(); ++e) named.insert(e.key());
        if (it.key() != "extensionsUsed" && it.key() != "extensionsRequired") walk(*it);
      }
    } else if (v.is_array()) {
      for (const auto& e : v) walk(e);
    }
  };
  walk(j);
  nlohmann::json used = nlohmann::json::array();
  for (const auto& e : j["extensionsUsed"])
    if (named.count(e.get<std::string>())) used.push_back(e);
  if (used.empty())
    j.erase("extensionsUsed");
  else
    j["extensionsUsed"] = used;
}

// assimp names a .gltf's buffer after the file it writes, the temporary one, and only where that name
// holds ".gltf": the buffer is staged under the output's name (scene.gltf, scene.GLTF, scene: scene.bin) and
// the uri follows. assimp writes one buffer.
void name_buffer(nlohmann::json& j, const std::filesystem::path& tmp, const std::filesystem::path& out,
                 base::OutputSet& outputs) {
  if (!j.contains("buffers")) return;
  bool named = false;
  for (auto& b : j["buffers"]) {
    if (!b.contains("uri") || !b["uri"].is_string()) continue;
    const std::string uri = b["uri"];
    if (uri.rfind("data:", 0) == 0) continue;
    if (named) throw Error(out.string() + ": assimp wrote more than one glTF buffer");
    const auto from = tmp.parent_path() / uri, to = gltf_buffer_path(out);
    std::error_code ec;
    std::filesystem::rename(from, outputs.stage(to), ec);
    if (ec) throw Error(out.string() + ": cannot write its buffer " + to.string() + " (" + ec.message() + ")");
    b["uri"] = to.filename().string();
    named = true;
  }
}

void drop_unused_extensions(const std::filesystem::path& file, bool binary, const std::filesystem::path& out,
                            base::OutputSet& outputs) {
  std::ifstream in(file, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  auto u32 = [&](size_t at) {
    std::uint32_t v;
    std::memcpy(&v, data.data() + at, 4);
    return v;
  };
  std::string text_out;
  const std::filesystem::path& out_path = out;
  if (!binary) {
    auto j = nlohmann::json::parse(data);
    prune(j);
    name_buffer(j, file, out_path, outputs);
    text_out = j.dump(2);
  } else {
    // GLB: a 12-byte header, then the JSON chunk (length, "JSON", text padded with spaces), then the rest.
    if (data.size() < 20 || u32(16) != 0x4E4F534Au) throw Error(file.string() + ": assimp wrote no GLB JSON chunk");
    const std::uint32_t json_len = u32(12);
    auto j = nlohmann::json::parse(data.substr(20, json_len));
    prune(j);
    std::string text = j.dump();
    text.append((4 - text.size() % 4) % 4, ' ');
    const std::string rest = data.substr(20 + json_len);
    auto put = [&](std::uint32_t v) { text_out.append(reinterpret_cast<const char*>(&v), 4); };
    text_out = data.substr(0, 8);
    put(static_cast<std::uint32_t>(12 + 8 + text.size() + rest.size()));
    put(static_cast<std::uint32_t>(text.size()));
    put(0x4E4F534Au);
    text_out += text + rest;
  }
  outputs.put(out, text_out);
}

}  // namespace

std::filesystem::path gltf_buffer_path(const std::filesystem::path& out) {
  const std::string stem = out.has_extension() ? out.stem().string() : out.filename().string();
  return out.parent_path() / (stem + ".bin");
}

void write_plan_gltf(const project::Project& p, const installation::InstallationList& list, double ceiling,
                     bool binary, base::OutputSet& outputs, const std::filesystem::path& out) {
  const std::filesystem::path tmp = outputs.stage(out);
  auto s = std::make_unique<aiScene>();  // its destructor frees everything hung on it below
  s->mNumMaterials = 2;
  s->mMaterials =
      new aiMaterial* [2] { material("ceiling", 0.85f, 0.85f, 0.82f), material("marker", 0.05f, 0.05f, 0.05f) };
  const size_t n = list.rows.size();
  s->mMeshes = new aiMesh*[2];
  const auto& b = p.bounds;
  s->mMeshes[0] = quad(b[0], b[1], b[2], b[3], ceiling, 0, "ceiling");
  s->mMeshes[1] = quad(-0.5, -0.5, 0.5, 0.5, 0.0, 1, "marker");  // a unit square at its node's origin
  s->mNumMeshes = 2;
  s->mRootNode = new aiNode("waymark");
  s->mRootNode->mNumChildren = static_cast<unsigned>(n + 1);
  s->mRootNode->mChildren = new aiNode*[n + 1];
  auto child = [&](unsigned mesh, const std::string& name) {
    auto* node = new aiNode(name);
    node->mParent = s->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{mesh};
    return node;
  };
  s->mRootNode->mChildren[0] = child(0, "ceiling");
  const double side = list.marker_size.value_or(0.20);  // drawn at 20 cm when no size is known
  for (size_t i = 0; i < n; ++i) {
    const auto& r = list.rows[i];
    std::string name = std::to_string(r.number) + " " + r.id;
    if (r.code >= 0) name += " (" + list.family + " " + std::to_string(r.code) + ")";
    aiNode* node = child(1, name);
    // At the marker's pose (installation_list): the node's origin is the face's centre, its turn the marker
    // frame's. The shared square faces down (-z of the plan) in its own frame: turned by Rx(pi) first, its
    // face is the marker's +z. In glTF's frame (x, z_plan, -y_plan): C M C^T.
    Eigen::Matrix3d C;
    C << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    const Eigen::Matrix3d M =
        C * installation::marker_rotation(r) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix() *
        C.transpose();
    aiMatrix4x4 scale, turn, move;
    aiMatrix4x4::Scaling(aiVector3D(static_cast<float>(side), 1.0f, static_cast<float>(side)), scale);
    turn = aiMatrix4x4(aiMatrix3x3(static_cast<float>(M(0, 0)), static_cast<float>(M(0, 1)), static_cast<float>(M(0, 2)),
                                   static_cast<float>(M(1, 0)), static_cast<float>(M(1, 1)), static_cast<float>(M(1, 2)),
                                   static_cast<float>(M(2, 0)), static_cast<float>(M(2, 1)), static_cast<float>(M(2, 2))));
    aiMatrix4x4::Translation(to_gltf(r.x, r.y, r.z), move);
    node->mTransformation = move * turn * scale;
    s->mRootNode->mChildren[i + 1] = node;
  }

  Assimp::Exporter ex;
  if (ex.Export(s.get(), binary ? "glb2" : "gltf2", tmp.string()) != aiReturn_SUCCESS)
    throw Error(out.string() + ": glTF export failed: " + ex.GetErrorString());
  drop_unused_extensions(tmp, binary, out, outputs);
}

}  // namespace waymark::exports::detail
