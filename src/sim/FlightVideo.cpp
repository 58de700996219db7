// writeFlightVideo(): an EGL surfaceless context, MuJoCo's scene with contact flashes, an ffmpeg pipe.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#include "cirrt/sim/FlightVideo.h"

#include "cirrt/primitive/Format.h"
#include "cirrt/sim/SimulationModel.h"

#include <ompl/util/Exception.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <mujoco/mujoco.h>
#include <sys/wait.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

namespace
{
    [[noreturn]] void fail(const std::string &message)
    {
        throw ompl::Exception("writeFlightVideo: " + message);
    }

    /** MuJoCo's errors while a guarded call runs: its message, and where to jump back to (MuJoCo's own handler
        would print "Press Enter to exit" and end the process). */
    thread_local std::jmp_buf *mujocoJump = nullptr;
    thread_local char mujocoMessage[512];

    void onMujocoError(const char *message)
    {
        if (mujocoJump == nullptr)  // (not ours: as MuJoCo would, without waiting for a key)
        {
            std::fprintf(stderr, "MuJoCo error: %s\n", message);
            std::_Exit(2);
        }
        std::snprintf(mujocoMessage, sizeof mujocoMessage, "%s", message);
        std::longjmp(*mujocoJump, 1);
    }

    /** Calls \e call (MuJoCo's C functions only: the jump back skips no C++ destructor) with MuJoCo's errors
        turned into an ompl::Exception naming \e what. mju_user_error is MuJoCo's global: one video at a time. */
    template <typename Call>
    void guarded(const char *what, Call call)
    {
        void (*previous)(const char *) = mju_user_error;
        std::jmp_buf jump;
        mujocoJump = &jump;
        mju_user_error = onMujocoError;
        if (setjmp(jump) == 0)
            call();
        else
        {
            mju_user_error = previous;
            mujocoJump = nullptr;
            fail(std::string(what) + ": MuJoCo: " + mujocoMessage);
        }
        mju_user_error = previous;
        mujocoJump = nullptr;
    }

    std::string eglError(const char *call)
    {
        std::ostringstream s;
        s << call << " failed (EGL error 0x" << std::hex << eglGetError() << ")";
        return s.str();
    }

    /** An OpenGL context of EGL on Mesa's surfaceless platform (no display, no window; MuJoCo renders into its
        own framebuffer), current on this thread while the object lives. */
    class OffscreenContext
    {
    public:
        OffscreenContext()
        {
            const auto getPlatformDisplay =
                reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
            display_ = getPlatformDisplay != nullptr
                           ? getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                           : eglGetDisplay(EGL_DEFAULT_DISPLAY);
            EGLint major = 0, minor = 0;
            if (display_ == EGL_NO_DISPLAY || eglInitialize(display_, &major, &minor) != EGL_TRUE)
                fail("off-screen rendering needs EGL (Debian's libegl1 and libegl-mesa0): " + eglError("eglInitialize"));
            const EGLint attributes[] = {EGL_RED_SIZE,   8,  EGL_GREEN_SIZE,      8,
                                         EGL_BLUE_SIZE,  8,  EGL_ALPHA_SIZE,      8,
                                         EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                         EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
            EGLConfig config = nullptr;
            EGLint count = 0;
            if (eglChooseConfig(display_, attributes, &config, 1, &count) != EGL_TRUE || count < 1)
                release(eglError("eglChooseConfig (an RGBA8 OpenGL configuration with a depth buffer)"));
            if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE)
                release(eglError("eglBindAPI(EGL_OPENGL_API)"));
            context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
            if (context_ == EGL_NO_CONTEXT)
                release(eglError("eglCreateContext"));
            if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE)
                release(eglError("eglMakeCurrent without a surface"));
        }
        ~OffscreenContext()
        {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT)
                eglDestroyContext(display_, context_);
            eglTerminate(display_);
        }
        OffscreenContext(const OffscreenContext &) = delete;
        OffscreenContext &operator=(const OffscreenContext &) = delete;

    private:
        [[noreturn]] void release(const std::string &why)
        {
            if (context_ != EGL_NO_CONTEXT)
                eglDestroyContext(display_, context_);
            eglTerminate(display_);
            fail("off-screen rendering: " + why);
        }

        EGLDisplay display_{EGL_NO_DISPLAY};
        EGLContext context_{EGL_NO_CONTEXT};
    };

    /** MuJoCo's abstract scene and its OpenGL resources, drawing into the off-screen buffer. */
    class Renderer
    {
    public:
        Renderer(const mjModel *model, int extraGeoms)
        {
            mjv_defaultScene(&scene_);
            mjr_defaultContext(&context_);
            mjv_defaultOption(&option_);
            try
            {
                guarded("mjv_makeScene", [&] { mjv_makeScene(model, &scene_, model->ngeom + extraGeoms); });
                guarded("mjr_makeContext", [&] { mjr_makeContext(model, &context_, mjFONTSCALE_150); });
                guarded("mjr_setBuffer", [&] { mjr_setBuffer(mjFB_OFFSCREEN, &context_); });
                if (context_.currentBuffer != mjFB_OFFSCREEN)
                    fail("MuJoCo has no off-screen buffer in this OpenGL context");
            }
            catch (...)  // (the destructor does not run for a constructor that throws)
            {
                mjr_freeContext(&context_);
                mjv_freeScene(&scene_);
                throw;
            }
        }
        ~Renderer()
        {
            mjr_freeContext(&context_);
            mjv_freeScene(&scene_);
        }
        Renderer(const Renderer &) = delete;
        Renderer &operator=(const Renderer &) = delete;

        mjvScene scene_;
        mjrContext context_;
        mjvOption option_;
    };

    /** The encoder: ffmpeg reading raw RGB frames on its standard input. */
    class Encoder
    {
    public:
        Encoder(const std::string &ffmpeg, const std::string &path, int width, int height, double fps)
        {
            std::ostringstream command;
            command << quote(ffmpeg) << " -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " << width << 'x' << height
                    << " -r " << cirrt::formatNumber(fps, 6) << " -i - -vf vflip -c:v libx264 -pix_fmt yuv420p "
                    << quote(path);
            command_ = command.str();
            previous_ = std::signal(SIGPIPE, SIG_IGN);  // an encoder that stops: an error, not a signal
            pipe_ = popen(command_.c_str(), "w");
            if (pipe_ == nullptr)
            {
                std::signal(SIGPIPE, previous_);
                fail("cannot start " + command_ + ": " + std::strerror(errno));
            }
        }
        ~Encoder()
        {
            if (pipe_ != nullptr)
                pclose(pipe_);
            std::signal(SIGPIPE, previous_);
        }
        Encoder(const Encoder &) = delete;
        Encoder &operator=(const Encoder &) = delete;

        void write(const std::vector<unsigned char> &rgb)
        {
            if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size())
                fail("ffmpeg stopped reading frames: " + command_);
        }

        void finish(const std::string &path)
        {
            const int status = pclose(pipe_);
            pipe_ = nullptr;
            if (status != 0)
                fail("ffmpeg could not write '" + path + "' (" +
                     (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                        : std::string("killed by a signal")) +
                     "): " + command_);
        }

    private:
        static std::string quote(const std::string &text)
        {
            std::string quoted = "'";
            for (char c : text)
                quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
            return quoted + "'";
        }

        std::string command_;
        FILE *pipe_{nullptr};
        void (*previous_)(int){SIG_DFL};
    };

    /** \e name as an executable on PATH (or the path itself when it has a slash), empty when there is none. */
    std::string findExecutable(const std::string &name)
    {
        namespace fs = std::filesystem;
        std::error_code error;
        if (name.find('/') != std::string::npos)
            return fs::is_regular_file(name, error) ? name : "";
        const char *path = std::getenv("PATH");
        std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
        for (std::string dir; std::getline(dirs, dir, ':');)
        {
            const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
            if (fs::is_regular_file(candidate, error))
                return candidate.string();
        }
        return "";
    }

    /** The user geoms of a frame: lines, spheres and discs added to the scene after MuJoCo's own. */
    class Overlay
    {
    public:
        explicit Overlay(mjvScene &scene) : scene_(scene)
        {
        }

        void line(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double width, const float rgba[4])
        {
            if ((b - a).norm() < 1e-9)
                return;
            if (mjvGeom *g = next())
            {
                mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
                mjv_makeConnector(g, mjGEOM_CAPSULE, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
            }
        }

        void sphere(const Eigen::Vector3d &center, double radius, const float rgba[4])
        {
            const mjtNum size[3] = {radius, radius, radius}, pos[3] = {center.x(), center.y(), center.z()};
            if (mjvGeom *g = next())
                mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
        }

        /** A flat cylinder of \e radius at \e center, its axis \e rotation's z column. */
        void disc(const Eigen::Vector3d &center, double radius, const Eigen::Matrix3d &rotation, const float rgba[4])
        {
            // (the model's convention, which mjv_initGeom turns into the scene's: radius, half height)
            const mjtNum size[3] = {radius, radius * 0.08, 0.0}, pos[3] = {center.x(), center.y(), center.z()};
            mjtNum mat[9];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    mat[3 * i + j] = rotation(i, j);
            if (mjvGeom *g = next())
                mjv_initGeom(g, mjGEOM_CYLINDER, size, pos, mat, rgba);
        }

    private:
        mjvGeom *next()
        {
            return scene_.ngeom < scene_.maxgeom ? &scene_.geoms[scene_.ngeom++] : nullptr;
        }

        mjvScene &scene_;
    };

    constexpr float planColor[4] = {0.12f, 0.47f, 0.71f, 0.9f};
    constexpr float pathColor[4] = {1.0f, 0.5f, 0.05f, 1.0f};
    constexpr float rotorColor[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    constexpr float flashColor[4] = {1.0f, 0.05f, 0.05f, 0.8f};
    constexpr float obstacleColor[4] = {0.72f, 0.77f, 0.84f, 0.35f};
    constexpr float cageColor[4] = {0.92f, 0.92f, 0.96f, 0.25f};
    constexpr int planPoints = 200, pathSegments = 300;

    /** Two directional lights from above besides the headlight (the model has none of its own). */
    void addLights(mjvScene &scene)
    {
        const float directions[2][3] = {{0.3f, 0.5f, -1.0f}, {-0.6f, -0.3f, -0.7f}};
        for (const auto &direction : directions)
        {
            if (scene.nlight >= mjMAXLIGHT)
                return;
            mjvLight &light = scene.lights[scene.nlight++];
            light = mjvLight{};
            std::copy(direction, direction + 3, light.dir);
            light.pos[2] = 10.0f;
            light.directional = 1;
            light.attenuation[0] = 1.0f;
            light.cutoff = 180.0f;
            for (int i = 0; i < 3; ++i)
            {
                light.ambient[i] = 0.15f;
                light.diffuse[i] = 0.55f;
                light.specular[i] = 0.2f;
            }
        }
    }
}  // namespace

std::size_t cirrt::writeFlightVideo(const Problem &problem, const VehicleParameters &vehicle,
                                    const SimulationRun &run, const MulticopterTrajectory *plan,
                                    const std::string &path, const FlightVideoSettings &settings)
{
    const auto &samples = run.samples;
    if (samples.empty())
        fail("the run has no samples (SimulationSettings::recordSamples)");
    if (!(settings.fps > 0.0) || !(settings.speed > 0.0) || !std::isfinite(settings.fps) ||
        !std::isfinite(settings.speed))
        fail("fps and speed must be positive and finite, got " + formatNumber(settings.fps) + " and " +
             formatNumber(settings.speed));
    const std::string ffmpeg = findExecutable(settings.ffmpeg);
    if (ffmpeg.empty())
        fail("the encoder '" + settings.ffmpeg + "' is not on PATH (Debian's package ffmpeg)");

    if (!std::ofstream(path))  // (ffmpeg would say so only after the first frames)
        fail("cannot write '" + path + "': " + std::strerror(errno));

    try  // (a failure leaves no partial video: the encoder is closed before the handler removes the file)
    {
        SimulationModel model(*problem.world, vehicle, run.calibration.parameters, problem.gravity, 1e-3);
        const mjModel *m = model.getModel();
        mjData *d = model.getData();
        OffscreenContext gl;
        Renderer renderer(m, planPoints + pathSegments + 64);
        mjvScene &scene = renderer.scene_;
        const mjrRect viewport = {0, 0, renderer.context_.offWidth, renderer.context_.offHeight};

        mjvCamera camera;
        mjv_defaultCamera(&camera);
        camera.type = mjCAMERA_TRACKING;
        camera.trackbodyid = mj_name2id(m, mjOBJ_BODY, "vehicle");
        camera.distance = std::max(1.2, 14.0 * vehicle.cageRadius);
        camera.elevation = -22.0;
        camera.azimuth = 125.0;

        std::vector<Eigen::Vector3d> planned;
        if (plan != nullptr && !plan->getSegments().empty())
            for (int i = 0; i <= planPoints; ++i)
                planned.push_back(
                    plan->stateAt(plan->getStartTime() + plan->getDuration() * i / planPoints).position);

        const double start = samples.front().time, end = samples.back().time;
        const double step = settings.speed / settings.fps;
        const auto frames = static_cast<std::size_t>(std::floor((end - start) / step + 1e-9)) + 1;
        Encoder encoder(ffmpeg, path, viewport.width, viewport.height, settings.fps);
        std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(viewport.width) * viewport.height);
        const std::size_t stride = std::max<std::size_t>(1, (samples.size() + pathSegments - 1) / pathSegments);
        std::size_t k = 0;  // the sample shown: the last at or before the frame's time
        for (std::size_t frame = 0; frame < frames; ++frame)
        {
            const double t = start + static_cast<double>(frame) * step;
            while (k + 1 < samples.size() && samples[k + 1].time <= t + 1e-12)
                ++k;
            const SimulationSample &s = samples[k];
            model.setVehicleState(s.position, Eigen::Vector3d::Zero(), s.attitude);
            guarded("mj_forward", [&] { mj_forward(m, d); });
            guarded("mjv_updateScene",
                    [&] { mjv_updateScene(m, d, &renderer.option_, nullptr, &camera, mjCAT_ALL, &scene); });
            // the obstacles light and see-through (the vehicle flies inside ducts), the cage too (the rotors inside)
            for (int g = 0; g < scene.ngeom; ++g)
                if (scene.geoms[g].objtype == mjOBJ_GEOM)
                {
                    const bool cage = scene.geoms[g].objid == model.getCageGeom();
                    const float *rgba = cage ? cageColor : obstacleColor;
                    std::copy(rgba, rgba + 4, scene.geoms[g].rgba);
                }
            addLights(scene);
            Overlay overlay(scene);  // the vehicle's parts and the flash first: the paths may fill what is left
            const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
            const double a = vehicle.armLength / std::sqrt(2.0);
            const int sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
            for (int i = 0; i < 4; ++i)
            {
                const Eigen::Vector3d rotor = s.position + R * Eigen::Vector3d(sx[i] * a, sy[i] * a, 0.0);
                overlay.line(s.position, rotor, 0.006, rotorColor);
                overlay.disc(rotor, 0.45 * vehicle.armLength, R, rotorColor);
            }
            bool flashing = false;
            for (const SimulatedContact &c : run.contacts)
                flashing = flashing || (c.time <= t + 1e-12 && t < c.time + settings.flash);
            if (flashing)
                overlay.sphere(s.position, 1.6 * vehicle.cageRadius, flashColor);
            for (std::size_t i = 1; i < planned.size(); ++i)
                overlay.line(planned[i - 1], planned[i], 0.006, planColor);
            for (std::size_t i = stride; i <= k; i += stride)
                overlay.line(samples[i - stride].position, samples[i].position, 0.008, pathColor);
            guarded("mjr_render", [&] { mjr_render(viewport, &scene, &renderer.context_); });
            const std::string text = "t = " + formatNumber(std::round(t * 100.0) / 100.0, 4) + " s" +
                                     (flashing ? "   CONTACT" : "");
            mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.c_str(), nullptr, &renderer.context_);
            mjr_readPixels(rgb.data(), nullptr, viewport, &renderer.context_);
            encoder.write(rgb);
        }
        encoder.finish(path);
        return frames;
    }
    catch (...)
    {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);
        throw;
    }
}
