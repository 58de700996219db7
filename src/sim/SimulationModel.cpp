// SimulationModel's MJCF writer (obstacles, cage, rotors), loading, vehicle state and rotors.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/SimulationModel.h"

#include "cirrt/primitive/Format.h"

#include <mujoco/mujoco.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <cstring>
#include <locale>
#include <sstream>

namespace
{
    constexpr const char *kModelFile = "cirrt_model.xml";

    /** Numbers in MJCF: C locale, round-trip precision. */
    class Writer
    {
    public:
        Writer()
        {
            out_.imbue(std::locale::classic());
            out_.precision(17);
        }
        template <typename T>
        Writer &operator<<(const T &value)
        {
            out_ << value;
            return *this;
        }
        Writer &vec(const Eigen::Vector3d &v)
        {
            out_ << v.x() << ' ' << v.y() << ' ' << v.z();
            return *this;
        }
        std::string str() const
        {
            return out_.str();
        }

    private:
        std::ostringstream out_;
    };

    void writeContact(Writer &w, const cirrt::ContactParameters &c)
    {
        w << " condim=\"3\" solref=\"" << -c.stiffness << ' ' << -c.damping << "\" solimp=\"" << c.impedance << ' '
          << c.impedance << " 0.001 0.5 2\" friction=\"" << c.friction << " 0 0\"";
    }

    void writeObstacle(Writer &w, Writer &assets, const cirrt::ConvexObstacle &o, std::size_t index,
                       const cirrt::ContactParameters &contact)
    {
        using Shape = cirrt::ConvexObstacle::Shape;
        w << "    <geom name=\"obstacle_" << index << "\"";
        switch (o.getShape())
        {
            case Shape::Box:
            {
                const Eigen::Quaterniond q(o.getRotation());
                w << " type=\"box\" pos=\"";
                w.vec(o.getCenter()) << "\" size=\"";
                w.vec(o.getHalfExtents()) << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z()
                                          << '"';
                break;
            }
            case Shape::Sphere:
                w << " type=\"sphere\" pos=\"";
                w.vec(o.getCenter()) << "\" size=\"" << o.getHalfExtents().x() << '"';
                break;
            case Shape::Hull:
            {
                // MuJoCo moves a mesh to its own inertial frame and places a geom with default pos/quat so that
                // the mesh stays where its vertices are.
                assets << "    <mesh name=\"hull_" << index << "\" vertex=\"";
                for (const auto &v : o.getVertices())
                    assets.vec(v) << ' ';
                assets << "\" face=\"";
                for (const auto &t : o.getTriangles())
                    assets << t.x() << ' ' << t.y() << ' ' << t.z() << ' ';
                assets << "\"/>\n";
                w << " type=\"mesh\" mesh=\"hull_" << index << '"';
                break;
            }
        }
        writeContact(w, contact);
        w << "/>\n";
    }

    std::string writeMjcf(const cirrt::World &world, const cirrt::VehicleParameters &vehicle,
                          const cirrt::ContactParameters &contact, double gravity, double timestep)
    {
        Writer assets, bodies;
        for (std::size_t i = 0; i < world.getObstacleCount(); ++i)
            writeObstacle(bodies, assets, world.getObstacle(i), i, contact);

        Writer w;
        w << "<mujoco model=\"cirrt\">\n"
          << "  <compiler angle=\"radian\"/>\n"
          << "  <option timestep=\"" << timestep << "\" gravity=\"0 0 " << -gravity << "\" integrator=\"Euler\"/>\n"
          << "  <asset>\n"
          << assets.str() << "  </asset>\n"
          << "  <worldbody>\n"
          << bodies.str() << "    <body name=\"vehicle\">\n"
          << "      <freejoint name=\"vehicle\"/>\n"
          << "      <inertial pos=\"0 0 0\" mass=\"" << vehicle.mass << "\" diaginertia=\"";
        w.vec(vehicle.inertia) << "\"/>\n"
                               << "      <geom name=\"cage\" type=\"sphere\" size=\"" << vehicle.cageRadius << '"';
        writeContact(w, contact);
        w << "/>\n";
        const double a = vehicle.armLength / std::sqrt(2.0);
        const int sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
        for (int i = 0; i < 4; ++i)
            w << "      <site name=\"rotor" << i << "\" pos=\"" << sx[i] * a << ' ' << sy[i] * a << " 0\"/>\n";
        w << "    </body>\n"
          << "  </worldbody>\n"
          << "  <actuator>\n";
        for (int i = 0; i < 4; ++i)
        {
            // diagonal rotors spin the same way: rotors 0 and 2 give +yaw moments, 1 and 3 give -yaw
            const double yaw = (i % 2 == 0 ? 1.0 : -1.0) * vehicle.yawMomentRatio;
            w << "    <general name=\"rotor" << i << "\" site=\"rotor" << i << "\" gear=\"0 0 1 0 0 " << yaw
              << "\" dyntype=\"filter\" dynprm=\"" << vehicle.motorTimeConstant
              << "\" gaintype=\"fixed\" gainprm=\"1\" biastype=\"none\" ctrllimited=\"true\" ctrlrange=\""
              << vehicle.rotorThrustMin() << ' ' << vehicle.rotorThrustMax() << "\"/>\n";
        }
        w << "  </actuator>\n"
          << "</mujoco>\n";
        return w.str();
    }

    struct VfsDeleter
    {
        void operator()(mjVFS *vfs) const
        {
            mj_deleteVFS(vfs);
            delete vfs;
        }
    };

    mjModel *loadFromText(const std::string &text)
    {
        // mjVFS holds 2000 file names of 1000 characters: too large for the stack
        std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
        mj_defaultVFS(vfs.get());
        if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(text.size())) != 0)
            throw ompl::Exception("SimulationModel: MuJoCo's virtual file system refused the model text");
        const int file = mj_findFileVFS(vfs.get(), kModelFile);
        std::memcpy(vfs->filedata[file], text.data(), text.size());
        char error[1000] = "";
        mjModel *model = mj_loadXML(kModelFile, vfs.get(), error, sizeof(error));
        if (model == nullptr)
            throw ompl::Exception(std::string("SimulationModel: MuJoCo rejected the model: ") + error);
        return model;
    }

    void requireFinite(const Eigen::Vector3d &v, const char *name)
    {
        if (!v.allFinite())
            throw ompl::Exception(std::string("SimulationModel: ") + name + " must be finite, got " +
                                  cirrt::formatVector(v, 3));
    }
}  // namespace

void cirrt::SimulationModel::ModelDeleter::operator()(mjModel *model) const
{
    mj_deleteModel(model);
}

void cirrt::SimulationModel::DataDeleter::operator()(mjData *data) const
{
    mj_deleteData(data);
}

cirrt::SimulationModel::SimulationModel(const World &world, const VehicleParameters &vehicle,
                                        const ContactParameters &contact, double gravity, double timestep)
  : vehicle_(vehicle), contact_(contact)
{
    vehicle.validate();
    contact.validate();
    if (!std::isfinite(gravity) || gravity < 0.0)
        throw ompl::Exception("SimulationModel: gravity must be non-negative and finite, got " +
                              formatNumber(gravity));
    if (!std::isfinite(timestep) || timestep <= 0.0 || timestep > 0.01)
        throw ompl::Exception("SimulationModel: the time step must be in (0, 0.01] s, got " + formatNumber(timestep));
    mjcf_ = writeMjcf(world, vehicle, contact, gravity, timestep);
    model_.reset(loadFromText(mjcf_));
    data_.reset(mj_makeData(model_.get()));
    if (!data_)
        throw ompl::Exception("SimulationModel: MuJoCo could not allocate the simulation data");
    cageGeom_ = mj_name2id(model_.get(), mjOBJ_GEOM, "cage");
    mj_forward(model_.get(), data_.get());
}

cirrt::SimulationModel::~SimulationModel() = default;
cirrt::SimulationModel::SimulationModel(SimulationModel &&) noexcept = default;
cirrt::SimulationModel &cirrt::SimulationModel::operator=(SimulationModel &&) noexcept = default;

void cirrt::SimulationModel::setContact(const ContactParameters &contact)
{
    contact.validate();
    contact_ = contact;
    mjModel *m = model_.get();
    for (int g = 0; g < m->ngeom; ++g)
    {
        m->geom_solref[g * mjNREF + 0] = -contact.stiffness;
        m->geom_solref[g * mjNREF + 1] = -contact.damping;
        m->geom_solimp[g * mjNIMP + 0] = contact.impedance;
        m->geom_solimp[g * mjNIMP + 1] = contact.impedance;
        m->geom_friction[g * 3 + 0] = contact.friction;
    }
}

void cirrt::SimulationModel::reset()
{
    mj_resetData(model_.get(), data_.get());
    mj_forward(model_.get(), data_.get());
}

double cirrt::SimulationModel::getTimestep() const
{
    return model_->opt.timestep;
}

double cirrt::SimulationModel::getTime() const
{
    return data_->time;
}

void cirrt::SimulationModel::setVehicleState(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
                                             const Eigen::Quaterniond &attitude, const Eigen::Vector3d &bodyRates)
{
    requireFinite(position, "position");
    requireFinite(velocity, "velocity");
    requireFinite(bodyRates, "body rates");
    if (!attitude.coeffs().allFinite() || attitude.norm() < 1e-9)
        throw ompl::Exception("SimulationModel: the attitude must be a finite non-zero quaternion");
    const Eigen::Quaterniond q = attitude.normalized();
    mjtNum *qpos = data_->qpos, *qvel = data_->qvel;
    for (int i = 0; i < 3; ++i)
    {
        qpos[i] = position[i];
        qvel[i] = velocity[i];
        qvel[3 + i] = bodyRates[i];
    }
    qpos[3] = q.w();
    qpos[4] = q.x();
    qpos[5] = q.y();
    qpos[6] = q.z();
    mj_forward(model_.get(), data_.get());
}

Eigen::Vector3d cirrt::SimulationModel::getPosition() const
{
    return {data_->qpos[0], data_->qpos[1], data_->qpos[2]};
}

Eigen::Vector3d cirrt::SimulationModel::getVelocity() const
{
    return {data_->qvel[0], data_->qvel[1], data_->qvel[2]};
}

Eigen::Quaterniond cirrt::SimulationModel::getAttitude() const
{
    return Eigen::Quaterniond(data_->qpos[3], data_->qpos[4], data_->qpos[5], data_->qpos[6]);
}

Eigen::Vector3d cirrt::SimulationModel::getBodyRates() const
{
    return {data_->qvel[3], data_->qvel[4], data_->qvel[5]};
}

void cirrt::SimulationModel::setRotorCommands(const std::array<double, 4> &thrusts)
{
    for (int i = 0; i < 4; ++i)
    {
        if (!std::isfinite(thrusts[i]))
            throw ompl::Exception("SimulationModel: rotor " + std::to_string(i) + " command must be finite, got " +
                                  formatNumber(thrusts[i]));
        data_->ctrl[i] = thrusts[i];
    }
}

void cirrt::SimulationModel::setRotorThrusts(const std::array<double, 4> &thrusts)
{
    for (int i = 0; i < 4; ++i)
    {
        if (!std::isfinite(thrusts[i]))
            throw ompl::Exception("SimulationModel: rotor " + std::to_string(i) + " thrust must be finite, got " +
                                  formatNumber(thrusts[i]));
        data_->act[i] = thrusts[i];
    }
    mj_forward(model_.get(), data_.get());
}

std::array<double, 4> cirrt::SimulationModel::getRotorThrusts() const
{
    return {data_->act[0], data_->act[1], data_->act[2], data_->act[3]};
}

void cirrt::SimulationModel::step()
{
    mj_step(model_.get(), data_.get());
}

int cirrt::SimulationModel::getCageContactCount() const
{
    int count = 0;
    for (int i = 0; i < data_->ncon; ++i)
        if (data_->contact[i].geom1 == cageGeom_ || data_->contact[i].geom2 == cageGeom_)
            ++count;
    return count;
}
