// FlightVideoSettings and writeFlightVideo(): a simulated flight rendered off screen by MuJoCo, ffmpeg-encoded.
// Part of cirrt (collision-inclusive RRT* for multicopters, an OMPL plugin); BSD 3-Clause License.

#ifndef CIRRT_SIM_FLIGHT_VIDEO_
#define CIRRT_SIM_FLIGHT_VIDEO_

#include "cirrt/io/ProblemFile.h"
#include "cirrt/planners/MulticopterTrajectory.h"
#include "cirrt/sim/TrajectorySimulator.h"
#include "cirrt/sim/VehicleParameters.h"

#include <cstddef>
#include <string>

namespace cirrt
{
    /** \brief How writeFlightVideo() films a flight. */
    struct FlightVideoSettings
    {
        /** \brief Frames per second of the video. */
        double fps{30.0};
        /** \brief Simulated seconds per second of video (0.5: half speed). */
        double speed{0.5};
        /** \brief The flash of a contact: the frames within this many simulated seconds after it (s). */
        double flash{0.12};
        /** \brief The encoder, found on PATH (Debian's ffmpeg: H.264 in MP4). */
        std::string ffmpeg{"ffmpeg"};
    };

    /** \brief Films a simulated flight with MuJoCo's own renderer, off screen, and encodes it with ffmpeg: the
        world and the vehicle of the SimulationModel of \e problem, placed at each frame's recorded state
        (SimulationRun::samples, which must be recorded), from a camera that tracks the vehicle; the planned path
        (\e plan, may be null) as a thin blue line and the executed path so far in orange; the rotors and arms
        drawn in the vehicle's attitude inside its see-through cage; each contact flashed as a red sphere around
        the cage; the simulated time written in a corner. 640 x 480 pixels (MuJoCo's default off-screen buffer).

        The OpenGL context is EGL's on Mesa's surfaceless platform, so no display or GPU is needed (Mesa renders
        in software, llvmpipe). Returns the number of frames written.
        \throws ompl::Exception when the run has no samples, EGL or the OpenGL context cannot be made (the EGL
        error), ffmpeg cannot be started, or the video cannot be written (ffmpeg's exit status). */
    std::size_t writeFlightVideo(const Problem &problem, const VehicleParameters &vehicle, const SimulationRun &run,
                                 const MulticopterTrajectory *plan, const std::string &path,
                                 const FlightVideoSettings &settings = FlightVideoSettings{});
}  // namespace cirrt

#endif
