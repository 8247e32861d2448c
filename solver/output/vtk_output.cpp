#include "output/vtk_output.hpp"

#include "io/atomic_file.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>

namespace sph {

FrameWriter::FrameWriter(std::string dir, std::vector<std::pair<double, int>> done)
    : dir_(std::move(dir)), frames_(std::move(done)) {
  std::filesystem::create_directories(dir_);
}

static vtkNew<vtkDoubleArray> vector_array(const char* name) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  return a;
}

static vtkNew<vtkDoubleArray> scalar_array(const char* name) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  return a;
}

static void write_polydata(vtkPolyData* pd, const std::string& path) {
  write_atomically_via(path, [&](const std::string& tmp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(tmp.c_str());
    w->SetInputData(pd);
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->Write();
  });
}

static void write_soil(const State& st, const std::string& path) {
  const auto& s = st.soil;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  auto vel = vector_array("velocity");
  auto disp = vector_array("displacement");
  vtkNew<vtkDoubleArray> stress;
  stress->SetName("stress");
  stress->SetNumberOfComponents(4);
  stress->SetComponentName(0, "xx");
  stress->SetComponentName(1, "yy");
  stress->SetComponentName(2, "xy");
  stress->SetComponentName(3, "zz");
  auto rho = scalar_array("density");
  auto p = scalar_array("pressure");
  auto eps = scalar_array("plastic_strain");
  vtkNew<vtkIntArray> id, body;
  id->SetName("particle_id");
  body->SetName("body_id");
  for (std::size_t a = 0; a < s.size(); ++a) {
    const vtkIdType k = pts->InsertNextPoint(s.x[a].x(), s.x[a].y(), 0.0);
    verts->InsertNextCell(1, &k);
    vel->InsertNextTuple3(s.v[a].x(), s.v[a].y(), 0.0);
    disp->InsertNextTuple3(s.x[a].x() - s.x0[a].x(), s.x[a].y() - s.x0[a].y(), 0.0);
    stress->InsertNextTuple4(s.s[a].xx, s.s[a].yy, s.s[a].xy, s.s[a].zz);
    rho->InsertNextValue(s.rho[a]);
    p->InsertNextValue(-s.s[a].mean());
    eps->InsertNextValue(s.plastic_strain[a]);
    id->InsertNextValue(s.id[a]);
    body->InsertNextValue(-1);  // soil
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetVerts(verts);
  for (vtkDataArray* arr : std::initializer_list<vtkDataArray*>{vel, disp, stress, rho, p, eps, id, body})
    pd->GetPointData()->AddArray(arr);
  write_polydata(pd, path);
}

static void write_bodies(const State& st, const std::string& path) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> body;
  body->SetName("body_id");
  auto vel = vector_array("velocity");
  auto angle = scalar_array("rotation_rad");
  for (std::size_t b = 0; b < st.rigid.bodies.size(); ++b) {
    const RigidBody& rb = st.rigid.bodies[b];
    const double c = std::cos(rb.angle), s = std::sin(rb.angle);
    std::vector<vtkIdType> ids;
    for (const Vec2& q : rb.outline) {
      const Vec2 x = rb.com + Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y());
      ids.push_back(pts->InsertNextPoint(x.x(), x.y(), 0.0));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    body->InsertNextValue(static_cast<int>(b));
    vel->InsertNextTuple3(rb.vel.x(), rb.vel.y(), 0.0);
    angle->InsertNextValue(rb.angle);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(body);
  pd->GetCellData()->AddArray(vel);
  pd->GetCellData()->AddArray(angle);
  write_polydata(pd, path);
}

static std::string frame_name(const std::string& series, int k) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%05d.vtp", series.c_str(), k);
  return buf;
}

void FrameWriter::write_collection(const std::string& series) const {
  write_atomically((std::filesystem::path(dir_) / (series + ".pvd")).string(), [&](std::ostream& o) {
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    o << std::setprecision(10);
    for (const auto& [t, k] : frames_)
      o << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << frame_name(series, k) << "\"/>\n";
    o << "  </Collection>\n</VTKFile>\n";
  });
}

void FrameWriter::write(const State& st, const Scene&) {
  const int k = static_cast<int>(frames_.size());
  frames_.emplace_back(st.t, k);
  if (st.soil.size() > 0) {
    write_soil(st, (std::filesystem::path(dir_) / frame_name("soil", k)).string());
    write_collection("soil");
  }
  if (!st.rigid.bodies.empty()) {
    write_bodies(st, (std::filesystem::path(dir_) / frame_name("bodies", k)).string());
    write_collection("bodies");
  }
}

}  // namespace sph
