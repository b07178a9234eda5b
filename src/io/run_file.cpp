#include "io/run_file.hpp"

#include <sstream>

namespace io {

Frame captureFrame(const dem::Simulation& sim) {
  const dem::Particles& p = sim.particles();
  const std::size_t n = p.size();
  Frame f;
  f.time = sim.time();
  f.position.resize(3 * n);
  f.velocity.resize(3 * n);
  f.angular_velocity.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    f.position[3 * i] = p.x[i]; f.position[3 * i + 1] = p.y[i]; f.position[3 * i + 2] = p.z[i];
    f.velocity[3 * i] = p.vx[i]; f.velocity[3 * i + 1] = p.vy[i]; f.velocity[3 * i + 2] = p.vz[i];
    f.angular_velocity[3 * i] = p.wx[i]; f.angular_velocity[3 * i + 1] = p.wy[i];
    f.angular_velocity[3 * i + 2] = p.wz[i];
    f.reinserted.push_back(p.reinserted[i]);
    f.active.push_back(sim.active()[i]);
    f.fixed.push_back(p.fixed[i]);
  }
  f.radius = p.radius;
  f.id = p.id;
  return f;
}

void writeFrame(H5Writer& file, const std::string& group, const Frame& f) {
  const std::size_t n = f.radius.size();
  file.writeScalar(group + "/time", f.time);
  file.writeDoubles(group + "/position", f.position, {n, 3});
  file.writeDoubles(group + "/velocity", f.velocity, {n, 3});
  file.writeDoubles(group + "/angular_velocity", f.angular_velocity, {n, 3});
  file.writeDoubles(group + "/radius", f.radius, {n});
  file.writeInts(group + "/reinserted", f.reinserted, {n});
  file.writeInts(group + "/active", f.active, {n});
  file.writeInts(group + "/fixed", f.fixed, {n});
  file.writeInts(group + "/id", f.id, {n});
}

Frame readFrame(const H5Reader& file, const std::string& group) {
  Frame f;
  f.time = file.readScalar(group + "/time");
  f.position = file.readDoubles(group + "/position");
  f.velocity = file.readDoubles(group + "/velocity");
  f.angular_velocity = file.readDoubles(group + "/angular_velocity");
  f.radius = file.readDoubles(group + "/radius");
  f.reinserted = file.readInts(group + "/reinserted");
  f.active = file.readInts(group + "/active");
  f.fixed = file.readInts(group + "/fixed");
  f.id = file.readInts(group + "/id");
  return f;
}

void writeRunSummary(H5Writer& file, const nlohmann::json& config, double base_height,
                     const cg::RunSampler& s) {
  writeRunSummary(file, config, base_height,
                  RunSummary{s.moments(), s.profile(), s.series(), s.massRate(), s.windowStart(), s.windowEnd()});
}

cg::TimeSeries readTimeSeries(const H5Reader& file) {
  cg::TimeSeries t;
  t.time = file.readDoubles("flow/time");
  t.discharged_mass = file.readDoubles("flow/discharged_mass");
  t.kinetic_energy = file.readDoubles("flow/kinetic_energy");
  t.free_surface = file.readDoubles("flow/free_surface");
  t.contacts = file.readDoubles("flow/contacts");
  t.mean_speed = file.readDoubles("flow/mean_speed");
  return t;
}

cg::TimeSeries readJoinedTimeSeries(const std::vector<std::string>& paths) {
  cg::TimeSeries s;
  for (const std::string& path : paths) {
    const cg::TimeSeries part = readTimeSeries(H5Reader(path));
    for (std::size_t k = 0; k < part.time.size(); ++k) {
      if (!s.time.empty() && part.time[k] <= s.time.back()) continue;
      s.time.push_back(part.time[k]);
      s.discharged_mass.push_back(part.discharged_mass[k]);
      s.kinetic_energy.push_back(part.kinetic_energy[k]);
      s.free_surface.push_back(part.free_surface[k]);
      s.contacts.push_back(part.contacts[k]);
      s.mean_speed.push_back(part.mean_speed[k]);
    }
  }
  return s;
}

dem::Particles particlesFromFrame(const Frame& f, double density) {
  dem::Particles p;
  for (std::size_t i = 0; i < f.radius.size(); ++i) {
    if (!f.active[i]) continue;
    p.add({f.position[3 * i], f.position[3 * i + 1], f.position[3 * i + 2]}, 2.0 * f.radius[i], density,
          f.fixed[i] != 0);
    const std::size_t k = p.size() - 1;
    p.vx[k] = f.velocity[3 * i]; p.vy[k] = f.velocity[3 * i + 1]; p.vz[k] = f.velocity[3 * i + 2];
    p.wx[k] = f.angular_velocity[3 * i];
    p.wy[k] = f.angular_velocity[3 * i + 1];
    p.wz[k] = f.angular_velocity[3 * i + 2];
    p.reinserted[k] = static_cast<std::uint8_t>(f.reinserted[i]);
    p.id[k] = f.id[i];
  }
  return p;
}

void writeRunSummary(H5Writer& file, const nlohmann::json& config, double base_height, const RunSummary& s) {
  file.writeString("system", config.at("system").get<std::string>());
  file.writeString("config", config.dump());
  file.writeString("cg_moment_names", nlohmann::json(cg::momentNames()).dump());
  file.writeScalar("base_height", base_height);
  const cg::BoxGrid& g = s.moments.grid();
  auto centres = [](const cg::GridAxis& a) {
    std::vector<double> c(a.count);
    for (std::size_t b = 0; b < a.count; ++b) c[b] = a.centre(b);
    return c;
  };
  file.writeDoubles("cg/grid/x", centres(g.x()), {g.x().count});
  file.writeDoubles("cg/grid/y", centres(g.y()), {g.y().count});
  file.writeDoubles("cg/grid/z", centres(g.z()), {g.z().count});
  file.writeScalar("cg/width", g.x().width);
  file.writeScalar("cg/samples", static_cast<double>(s.moments.samples()));
  file.writeScalar("cg/sample_volume", g.boxVolume());
  file.writeDoubles("cg/moments", s.moments.sums(), {g.z().count, g.y().count, g.x().count, cg::moment::kPerBox});
  file.writeDoubles("profile/y_edges", s.profile.edges(), {s.profile.edges().size()});
  file.writeDoubles("profile/counts", s.profile.counts(), {s.profile.counts().size()});
  const cg::TimeSeries& t = s.series;
  const std::size_t T = t.time.size();
  file.writeDoubles("flow/time", t.time, {T});
  file.writeDoubles("flow/discharged_mass", t.discharged_mass, {T});
  file.writeDoubles("flow/kinetic_energy", t.kinetic_energy, {T});
  file.writeDoubles("flow/free_surface", t.free_surface, {T});
  file.writeDoubles("flow/contacts", t.contacts, {T});
  file.writeDoubles("flow/mean_speed", t.mean_speed, {T});
  file.writeScalar("flow/mass_rate", s.mass_rate);
  file.writeScalar("flow/window_start", s.window_start);
  file.writeScalar("flow/window_end", s.window_end);
}

std::string xdmfForFrames(const std::string& h5_name, const std::vector<std::string>& groups,
                          const std::vector<double>& times, std::size_t n) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const std::string& g = groups[k];
    x << "   <Grid Name=\"" << g << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << times[k] << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "    <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << n
      << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/" << g
      << "/position</DataItem></Geometry>\n";
    for (const char* v : {"velocity", "angular_velocity"})
      x << "    <Attribute Name=\"" << v << "\" AttributeType=\"Vector\" Center=\"Node\"><DataItem Dimensions=\"" << n
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/" << g << "/" << v
        << "</DataItem></Attribute>\n";
    x << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << n
      << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/" << g
      << "/radius</DataItem></Attribute>\n";
    for (const char* v : {"reinserted", "active", "fixed"})
      x << "    <Attribute Name=\"" << v << "\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << n
        << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << h5_name << ":/" << g << "/" << v
        << "</DataItem></Attribute>\n";
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace io
