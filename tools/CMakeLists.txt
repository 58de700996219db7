# Command-line tools, installed with the library.
add_executable(cirrt_plan cirrt_plan.cpp)
target_link_libraries(cirrt_plan PRIVATE cirrt::cirrt)
target_compile_options(cirrt_plan PRIVATE ${CIRRT_WARNINGS})
target_compile_definitions(cirrt_plan PRIVATE CIRRT_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/demos/plot_plan.py")
install(TARGETS cirrt_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Plans flown in MuJoCo (cirrt::sim), when the library is built.
if(TARGET cirrt_sim)
    add_executable(cirrt_simulate cirrt_simulate.cpp)
    target_link_libraries(cirrt_simulate PRIVATE cirrt::sim)
    target_compile_options(cirrt_simulate PRIVATE ${CIRRT_WARNINGS})
    target_compile_definitions(cirrt_simulate PRIVATE
        CIRRT_SIM_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/demos/plot_simulation.py")
endif()

# The scaling benchmark's runner (make bench-scaling).
add_executable(cirrt_scaling cirrt_scaling.cpp)
target_link_libraries(cirrt_scaling PRIVATE cirrt::cirrt)
target_compile_options(cirrt_scaling PRIVATE ${CIRRT_WARNINGS})

if(CIRRT_BUILD_TESTS)
    set(configs ${PROJECT_SOURCE_DIR}/benchmark_configs)
    set(data ${PROJECT_SOURCE_DIR}/tests/data)
    set(out ${CMAKE_CURRENT_BINARY_DIR})
    # Every command-line test runs through tests/cli/run_and_check.py: the exit status, the output, and each file
    # the command writes (exists and parses). A test that needs CIRRTstar's solution runs on an iteration budget
    # (--iterations, with a --time far above what it takes, even sanitized on a busy machine): the tunnel's first
    # solution comes within 600 iterations.
    set(csv_header "t,x,y,z,vx,vy,vz,ax,ay,az,jx,jy,jz,thrust,body_rate_bound,segment,collision")
    # exit status 0: solved, with every output written
    add_test(NAME CirrtPlan.SolvesTheTunnel
        COMMAND ${run_and_check} --remove ${out}/tunnel.json --remove ${out}/tunnel.csv
                --output "tunnel: solved planner=CIRRTstar " --json ${out}/tunnel.json --csv "${out}/tunnel.csv,${csv_header},10"
                -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --time 60 --iterations 1500 --seed 1 --json ${out}/tunnel.json
                --csv ${out}/tunnel.csv)
    # an iteration budget and a seed give the same plan, byte for byte, whatever the machine's speed
    add_test(NAME CirrtPlan.IterationBudgetGivesTheSamePlan
        COMMAND ${run_and_check} --remove ${out}/same-a.json --remove ${out}/same-b.json
                --output "tunnel: solved planner=CIRRTstar .*nodes=[0-9]+ .*tunnel: solved planner=CIRRTstar"
                --json ${out}/same-a.json --same ${out}/same-a.json,${out}/same-b.json
                -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --iterations 1200 --time 60 --seed 4
                --json ${out}/same-a.json
                --and $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --iterations 1200 --time 60 --seed 4
                --json ${out}/same-b.json)
    # with threads too (the iterations counted over them)
    add_test(NAME CirrtPlan.ThreadsGiveTheSamePlan
        COMMAND ${run_and_check} --remove ${out}/threads-a.json --remove ${out}/threads-b.json
                --output "tunnel: solved planner=CIRRTstar .*tunnel: solved planner=CIRRTstar"
                --json ${out}/threads-a.json --same ${out}/threads-a.json,${out}/threads-b.json
                -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --iterations 1200 --time 60 --seed 4 --threads 2
                --json ${out}/threads-a.json
                --and $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --iterations 1200 --time 60 --seed 4
                --threads 2 --json ${out}/threads-b.json)
    # the plans of every benchmark problem (both planners, 1 and 2 threads, exchanges) byte for byte as recorded in
    # tests/data/plan_oracle.csv (check_plan_oracle.py --record writes it anew when a change is meant to change plans);
    # not in the sanitizer build, which runs the same code more slowly
    if(NOT CIRRT_SANITIZE)
        add_test(NAME CirrtPlan.EveryProblemsPlansAsRecorded
            COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/check_plan_oracle.py
                    $<TARGET_FILE_DIR:cirrt_plan> ${configs} ${data}/plan_oracle.csv)
        set_tests_properties(CirrtPlan.EveryProblemsPlansAsRecorded PROPERTIES TIMEOUT 900)
    endif()
    add_test(NAME CirrtPlan.CollisionExclusiveByName
        COMMAND ${run_and_check} --output "solved planner=CERRTstar .* collision_nodes=0 contacts=0"
                -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --planner cerrtstar --time 60 --iterations 1500 --seed 1)
    # two entries of one type (OMPL.app's way to configure CI and CE): the first, or the one named
    add_test(NAME CirrtPlan.FirstEntryOfAType
        COMMAND ${run_and_check} --output "solved planner=CI-RRT\\* .*collision_nodes=[1-9]"
                -- $<TARGET_FILE:cirrt_plan> ${data}/two_entries.cfg --time 60 --iterations 1500 --seed 1)
    add_test(NAME CirrtPlan.EntryByName
        COMMAND ${run_and_check} --output "solved planner=CE-RRT\\* .*collision_nodes=0 "
                -- $<TARGET_FILE:cirrt_plan> ${data}/two_entries.cfg --planner CE-RRT* --time 60 --iterations 1500 --seed 1)
    # a control planner's path (approximate on the tunnel, exit status 1; exact, 0) is reported with its figures,
    # not nan, at any speed: SST's tree has its start state from the first iteration
    add_test(NAME CirrtPlan.ControlPlannerFigures
        COMMAND ${run_and_check} --exit 0,1
                --output "(solved|approximate) planner=control_SST \\(jerk\\) trajectory_time=[0-9]" --not-output nan
                -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --planner control_sst --time 0.2 --seed 1)
    # the scaling runner: exit 0, one CSV row per snapshot (header once), the best trajectory checked. The snapshots
    # at 0.01 s * 10^(k/10) up to 0.2 s are written however slow the iterations: 14 of them (more if the last
    # iteration ends late) and the last.
    add_test(NAME CirrtScaling.WritesTheCsv
        COMMAND ${run_and_check} --remove ${out}/scaling.csv
                --csv "${out}/scaling.csv,problem,index,seed,time,nodes,iterations,primitives,best_time,planner,parameters,30"
                --rows "${out}/scaling.csv,problem,.*,=1" --rows "${out}/scaling.csv,tunnel,on,1,.*,15"
                --rows "${out}/scaling.csv,tunnel,off,1,.*,15"
                -- $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg --time 0.2 --index on --csv ${out}/scaling.csv
                --and $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg --time 0.2 --index off --csv ${out}/scaling.csv)
    add_test(NAME CirrtScaling.ChecksTheTrajectory
        COMMAND ${run_and_check} --remove ${out}/scaling2.csv --output "checked valid"
                --csv "${out}/scaling2.csv,problem,index,seed,time,nodes,iterations,primitives,best_time,planner,parameters,20"
                -- $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg --time 1 --csv ${out}/scaling2.csv)
    # the convergence benchmark's pieces: CERRTstar in paper mode and CIRRTstar with its defaults, then the plot, the
    # aggregate (every checkpoint both runs reached, one row per planner and mode) and the table on standard output
    # (a wall-clock run: "none" where a slow machine has no trajectory yet)
    add_test(NAME CirrtScaling.ConvergencePlot
        COMMAND ${run_and_check} --remove ${out}/convergence.csv --remove ${out}/convergence.png
                --remove ${out}/convergence-summary.csv --output "CERRTstar paper=1 index=default seed=2: .* checked valid"
                --output "\\| tunnel \\| CERRTstar \\| paper=1 \\| 1 \\| ([0-9.]+|none) \\| ([0-9.]+ \\([0-9.]+\\)|none) \\|"
                --output "\\| tunnel \\| CIRRTstar \\| defaults \\| 1 \\|"
                --csv "${out}/convergence.csv,problem,index,seed,time,nodes,iterations,primitives,best_time,planner,parameters,30"
                --rows "${out}/convergence.csv,tunnel,default,2,.*,CERRTstar,paper=1,15"
                --rows "${out}/convergence.csv,tunnel,default,1,.*,CIRRTstar,-,15"
                --csv "${out}/convergence-summary.csv,problem,planner,mode,time,runs,solved,q1,median,q3,20"
                --png ${out}/convergence.png
                -- $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg --time 0.3 --planner cerrtstar --set paper=1
                   --seed 2 --index default --csv ${out}/convergence.csv
                --and $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg --time 0.3 --seed 1 --index default
                   --csv ${out}/convergence.csv
                --and /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/plot_convergence.py ${out}/convergence.csv
                   ${configs}/best_known.csv ${out}/convergence.png --aggregate ${out}/convergence-summary.csv)
    cirrt_bad_input_tests(PREFIX CirrtScaling FILES ${out}/scaling4.csv
        COMMAND $<TARGET_FILE:cirrt_scaling> ${configs}/tunnel.cfg --csv ${out}/scaling4.csv
        CASES
            "index|--index|maybe|--index: expected on, off or default, got 'maybe'"
            "seed|--seed|1.5|--seed: expected a non-negative integer, got '1.5'"
            "option|--bogus|--bogus: unknown option"
            "set_without_value|--set|paper|--set: expected PARAM=VALUE, got 'paper'"
            "set_bad_value|--set|refinement_share=3|parameter 'refinement_share' = '3': CIRRTstar: refinement_share must be in \\[0, 0.9\\], got 3"
            "set_unknown|--set|bogus=1|unknown parameter"
            "stock_planner|--planner|geometric_rrt|--planner: geometric_rrt is not CIRRTstar or CERRTstar"
            "second_file|${configs}/gap.cfg|gap.cfg: only one problem file is accepted")
    # exit status 1: not solved in time (at any speed: the goal is unreachable); the plan file is still written
    add_test(NAME CirrtPlan.UnreachableGoalExits1
        COMMAND ${run_and_check} --exit 1 --remove ${out}/unreachable.json --output "not_solved planner="
                --json ${out}/unreachable.json
                -- $<TARGET_FILE:cirrt_plan> ${data}/unreachable.cfg --time 0.2 --json ${out}/unreachable.json)
    # exit status 2, a message naming the option, key or file, and no file written
    cirrt_bad_input_tests(PREFIX CirrtPlan FILES ${out}/bad_input.json ${out}/bad_input.csv
        COMMAND $<TARGET_FILE:cirrt_plan>
        CASES
            "missing_file|--planner|cirrtstar|/nonexistent.cfg|nonexistent.cfg"
            "unknown_planner|${configs}/tunnel.cfg|--planner|rrtconnect|unknown planner 'rrtconnect'"
            "ambiguous_planner|${configs}/tunnel.cfg|--planner|rrt|ambiguous planner name 'rrt': one of geometric_rrt, control_rrt"
            "control_planner_json|${configs}/tunnel.cfg|--planner|control_sst|--json|${out}/bad_input.json|piecewise-constant jerk"
            "bad_time|${configs}/tunnel.cfg|--time|-1|--time"
            "bad_seed|${configs}/tunnel.cfg|--seed|x|--seed"
            "bad_inline_obstacles|${configs}/tunnel.cfg|--inline-obstacles|-5|--inline-obstacles"
            "unknown_option|${configs}/tunnel.cfg|--bogus|--bogus"
            "bad_planner_value|${data}/bad_planner.cfg|parameter 'goal_bias' = '7': CIRRTstar: goal_bias must be in \\[0, 1\\], got 7"
            "bad_refinement_share|${data}/bad_refinement_share.cfg|parameter 'refinement_share' = '0.95': CIRRTstar: refinement_share must be in \\[0, 0.9\\], got 0.95"
            "bad_min_normal_speed|${data}/bad_min_normal_speed.cfg|key 'collision.min_normal_speed' in \\[problem\\]: must not be negative, got '-1'"
            "bad_clearance|${data}/bad_clearance.cfg|key 'vehicle.clearance' in \\[problem\\]: expected a number, got 'abc'"
            "bad_min_normal_speed_parameter|${data}/bad_min_normal_speed_parameter.cfg|parameter 'min_normal_speed' = '200': CIRRTstar: min_normal_speed must be in \\[0, 100\\] m/s, got 200"
            "unknown_planner_parameter|${data}/unknown_param.cfg|line 11.*range.*unknown parameter"
            "huge_horizon|${data}/huge_horizon.cfg|time_horizon.*out of range"
            "huge_time|${configs}/tunnel.cfg|--time|1e10|--time"
            "tiny_csv_step|${configs}/tunnel.cfg|--csv-step|1e-300|--csv|${out}/bad_input.csv|--csv-step"
            "bad_real_parameter|${data}/bad_goal_bias.cfg|line 14: planner 'cirrtstar': parameter 'goal_bias' = 'abc'"
            "bad_bool_parameter|${data}/bad_bool.cfg|line 14: .*'prescreen' = 'maybe': expected 0 or 1"
            "negative_unsigned_parameter|${data}/bad_unsigned.cfg|line 14: .*'neighbour_index_min_nodes' = '-1': the planner would read it as 4294967295: CIRRTstar: neighbour_index_min_nodes must be in \\[0, 1000000000\\]"
            "fractional_integer_parameter|${data}/bad_integer.cfg|line 14: .*'neighbour_index_min_nodes' = '1.5': the planner would read it as 1 \\(expected an integer\\)"
            "directory|${data}|is a directory"
            "corrupt_map|${data}/corrupt_map.cfg|corrupt_map.ot: truncated or corrupt data: the file ends before the header.s 975 nodes"
            "too_many_threads|${configs}/tunnel.cfg|--threads|2000|parameter 'threads' = '2000': CIRRTstar: threads must be in \\[0, 1024\\]"
            "bad_threads|${configs}/tunnel.cfg|--threads|two|--threads"
            "threads_for_a_stock_planner|${configs}/tunnel.cfg|--planner|geometric_rrt|--threads|2|--threads: only cirrtstar and cerrtstar")
    # the tests above share bad_input.*: one at a time
    set_property(TEST CirrtPlan.BadInputExits2_control_planner_json CirrtPlan.BadInputExits2_tiny_csv_step
        PROPERTY RESOURCE_LOCK cirrt_plan_bad_input)
endif()

if(CIRRT_BUILD_TESTS)
    # the picture: cirrt_plan runs demos/plot_plan.py with Debian's python3 on the plan it wrote beside it
    add_test(NAME CirrtPlan.PlotsTheTunnel
        COMMAND ${run_and_check} --remove ${out}/tunnel.png --remove ${out}/tunnel.png.json
                --png ${out}/tunnel.png --json ${out}/tunnel.png.json
                -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --time 60 --iterations 1500 --plot ${out}/tunnel.png --seed 2)
    if(CIRRT_VIEWER)
        # the interactive viewer in a real browser (tests/cli/viewer_page_test.py: headless Chromium, software
        # WebGL): drawn, the trajectory's colours and the vehicle on the screen, the slider moves the vehicle to the
        # trajectory's end, no console error; on corridor3d (walls, floor and ceiling hit) and on the noisy hall
        # (365 836 boxes, the large-world case)
        set(viewer_test /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/viewer_page_test.py)
        add_test(NAME CirrtPlan.HtmlViewerOfCorridor3d
            COMMAND ${run_and_check} --remove ${out}/corridor3d.html --remove ${out}/corridor3d-view.png
                    --output "corridor3d: solved" --output "drawn, slider moves the vehicle, no console errors"
                    --text ${out}/corridor3d.html --png ${out}/corridor3d-view.png
                    --rows "${out}/corridor3d.html,<script type=.application/json. id=.cirrt-scene.>[{].*cirrt.viewer.v1.*,=1"
                    -- $<TARGET_FILE:cirrt_plan> ${configs}/corridor3d.cfg --time 60 --iterations 3000 --seed 1
                    --html ${out}/corridor3d.html
                    --and ${viewer_test} ${out}/corridor3d.html --obstacles 10 --screenshot ${out}/corridor3d-view.png)
        add_test(NAME CirrtPlan.HtmlViewerOfTheNoisyHall
            COMMAND ${run_and_check} --remove ${out}/hall.html --output "hall: solved"
                    --output "drawn, slider moves the vehicle, no console errors" --text ${out}/hall.html
                    -- $<TARGET_FILE:cirrt_plan> ${configs}/hall.cfg --time 60 --iterations 500 --seed 1
                    --html ${out}/hall.html
                    --and ${viewer_test} ${out}/hall.html --obstacles 365836)
        set_tests_properties(CirrtPlan.HtmlViewerOfCorridor3d CirrtPlan.HtmlViewerOfTheNoisyHall
            PROPERTIES RESOURCE_LOCK chromium TIMEOUT 600)
        # a directory that cannot be written: exit 2, no page
        add_test(NAME CirrtPlan.HtmlToAMissingDirectoryExits2
            COMMAND ${run_and_check} --exit 2 --output "html: cannot write '/nonexistent/dir/plan.html': No such file"
                    --absent /nonexistent/dir/plan.html
                    -- $<TARGET_FILE:cirrt_plan> ${configs}/tunnel.cfg --time 60 --iterations 600 --seed 1
                    --html /nonexistent/dir/plan.html --quiet)
    endif()
    # a plan of a map names the map: the room's 976 boxes are above --inline-obstacles 100, so the JSON holds the
    # map's file, size and CRC-32 and no box; --plot draws it from that file (plot_plan.py's own OctoMap reader)
    add_test(NAME CirrtPlan.MapPlanNamesItsMapAndIsPlottedFromIt
        COMMAND ${run_and_check} --remove ${out}/map-plan.json --remove ${out}/map-plan.png
                --output "room: solved planner=CIRRTstar" --json ${out}/map-plan.json --png ${out}/map-plan.png
                --rows "${out}/map-plan.json, *\"obstacles\": null,?,=1"
                --rows "${out}/map-plan.json, *\"obstacle_count\": 976,?,=1"
                --rows "${out}/map-plan.json, *\"crc32\": [0-9]+,?,=1"
                --rows "${out}/map-plan.json, *\"name\": \"room.bt\",?,=1"
                -- $<TARGET_FILE:cirrt_plan> ${configs}/room.cfg --seed 12 --iterations 300 --time 60
                --inline-obstacles 100 --json ${out}/map-plan.json --plot ${out}/map-plan.png --quiet)
    set_tests_properties(CirrtPlan.MapPlanNamesItsMapAndIsPlottedFromIt PROPERTIES FIXTURES_SETUP map_plan)
    if(TARGET cirrt_simulate)
        set(sim_header "run,t,x,y,z,vx,vy,vz,ref_x,ref_y,ref_z,plan_x,plan_y,plan_z,tracking_error,roll,pitch,yaw,wx,wy,wz,thrust,contact,boost")
        # the tunnel's collision-inclusive plan (fixed seed and iterations) flown twice: both reach the goal, the
        # first contact matched to the plan's; JSON, CSV and the picture written
        add_test(NAME CirrtSimulate.FliesTheTunnelPlan
            COMMAND ${run_and_check} --remove ${out}/sim-plan.json --remove ${out}/sim.json --remove ${out}/sim.csv
                    --remove ${out}/sim.png
                    --output "runs=2 success=2 success_rate=1.000" --output "run seed=1 success reached_goal=1 .*matched=[1-9]"
                    --json ${out}/sim.json --rows "${out}/sim.json, *\"reached_goal\": true,,=2"
                    --rows "${out}/sim.json, *\"format\": \"cirrt.simulation.v1\",,=1"
                    --rows "${out}/sim.json, *\"planned_time\": [0-9.]+,,2"
                    --csv "${out}/sim.csv,${sim_header},4000" --png ${out}/sim.png
                    -- $<TARGET_FILE:cirrt_plan> ${data}/tunnel_paper.cfg --time 60 --iterations 3000 --seed 1
                    --json ${out}/sim-plan.json --quiet
                    --and $<TARGET_FILE:cirrt_simulate> ${configs}/tunnel.cfg ${out}/sim-plan.json --runs 2
                    --json ${out}/sim.json --csv ${out}/sim.csv --plot ${out}/sim.png --quiet)
        # a flight of make bench-flights that flipped over (issue 33): the 3D hairpin's plan of seed 5 (1 s, its tree
        # left out) strikes the end wall at 6 m/s with 2.8 m/s along it, and the contact's friction pitches the cage
        # at about 17 rad/s; with the collective floor while boosted (--boost-thrust, default 0.35) the rotors stop
        # the spin and the flight reaches the goal, without it (0) the vehicle flips over
        add_test(NAME CirrtSimulate.ImpactSpinIsStoppedByTheBoostedCollective
            COMMAND ${run_and_check} --remove ${out}/sim-spin.json
                    --output "run seed=5 success reached_goal=1 .*contacts=1 matched=1"
                    --json ${out}/sim-spin.json --rows "${out}/sim-spin.json, *\"reached_goal\": true,,=1"
                    --rows "${out}/sim-spin.json, *\"boost_thrust_fraction\": 0.35,,=1"
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/hairpin3d.cfg ${data}/hairpin3d_spin_plan.json --seed 5
                    --json ${out}/sim-spin.json)
        add_test(NAME CirrtSimulate.ImpactSpinFlipsTheVehicleWithoutTheBoostedCollective
            COMMAND ${run_and_check} --remove ${out}/sim-spin0.json --exit 1
                    --output "run seed=5 failure reached_goal=0 .*flipped over at t = 2\\.[0-9]+"
                    --json ${out}/sim-spin0.json --rows "${out}/sim-spin0.json, *\"reached_goal\": false,,=1"
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/hairpin3d.cfg ${data}/hairpin3d_spin_plan.json --seed 5
                    --boost-thrust 0 --json ${out}/sim-spin0.json)
        # the plan of a map (CirrtPlan.MapPlanNamesItsMapAndIsPlottedFromIt) is flown in the problem's map, checked to
        # be the one planned in, and plotted (plot_simulation.py reads the map); the same plan with another CRC-32 is
        # refused, naming the key
        add_test(NAME CirrtSimulate.FliesAMapPlanInItsMap
            COMMAND ${run_and_check} --exit 0,1 --remove ${out}/sim-map.json --remove ${out}/map-plan-other.json
                    --remove ${out}/sim-map.png --output "room: runs=1 " --json ${out}/sim-map.json --png ${out}/sim-map.png
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/room.cfg ${out}/map-plan.json --json ${out}/sim-map.json
                    --plot ${out}/sim-map.png --quiet
                    --and /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d['world']['file']['crc32'] ^= 1; json.dump(d, open(sys.argv[2], 'w'))"
                    ${out}/map-plan.json ${out}/map-plan-other.json)
        set_tests_properties(CirrtSimulate.FliesAMapPlanInItsMap PROPERTIES FIXTURES_REQUIRED map_plan)
        add_test(NAME CirrtSimulate.RefusesAMapPlanOfAnotherMap
            COMMAND ${run_and_check} --exit 2 --remove ${out}/sim-map-other.json --absent ${out}/sim-map-other.json
                    --output "map-plan-other.json: key 'world.file.crc32': the plan was made in a world file of [0-9]+, the problem's .*room.bt' has [0-9]+ \\(another or a changed map\\)"
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/room.cfg ${out}/map-plan-other.json
                    --json ${out}/sim-map-other.json --quiet)
        set_tests_properties(CirrtSimulate.RefusesAMapPlanOfAnotherMap PROPERTIES
            DEPENDS CirrtSimulate.FliesAMapPlanInItsMap FIXTURES_REQUIRED map_plan)
        # no plan file: plan the gap first, then fly it perturbed with replanning on an iteration budget
        add_test(NAME CirrtSimulate.PlansFirstAndReplans
            COMMAND ${run_and_check} --remove ${out}/sim-replan.json --exit 0,1
                    --output "gap: runs=3 " --output "replans=[1-9]"
                    --json ${out}/sim-replan.json --rows "${out}/sim-replan.json, *\"solved\": (true|false),,1"
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/gap.cfg --time 60 --iterations 3000 --runs 3 --seed 1
                    --perturb --replan --replan-iterations 300 --replan-time 5 --json ${out}/sim-replan.json --quiet)
        set_tests_properties(CirrtSimulate.PlansFirstAndReplans PROPERTIES TIMEOUT 300)
        # with threads, planning and replanning on iteration budgets: the same flight twice
        add_test(NAME CirrtSimulate.ThreadsReplanReproducibly
            COMMAND ${run_and_check} --remove ${out}/sim-threads-a.json --remove ${out}/sim-threads-b.json --exit 0,1
                    --output "gap: runs=1 " --output "replans=[1-9]"
                    --json ${out}/sim-threads-a.json --same ${out}/sim-threads-a.json,${out}/sim-threads-b.json
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/gap.cfg --time 60 --iterations 2000 --threads 2 --seed 3
                    --perturb --replan --replan-iterations 300 --replan-time 5 --json ${out}/sim-threads-a.json --quiet
                    --and $<TARGET_FILE:cirrt_simulate> ${configs}/gap.cfg --time 60 --iterations 2000 --threads 2 --seed 3
                    --perturb --replan --replan-iterations 300 --replan-time 5 --json ${out}/sim-threads-b.json --quiet)
        set_tests_properties(CirrtSimulate.ThreadsReplanReproducibly PROPERTIES TIMEOUT 300)
        cirrt_bad_input_tests(PREFIX CirrtSimulate FILES ${out}/sim_bad.json
            COMMAND $<TARGET_FILE:cirrt_simulate> --json ${out}/sim_bad.json
            CASES
                "plan_for_another_problem|${configs}/tunnel.cfg|${data}/gap_plan_stub.json|problem.name': the plan is for problem \"gap\", not 'tunnel'"
                "not_a_trajectory|${configs}/tunnel.cfg|${data}/not_a_plan.json|not_a_plan.json: key 'format': expected \"cirrt.trajectory.v1\", got \"cirrt.simulation.v1\""
                "not_json|${configs}/tunnel.cfg|${configs}/tunnel.cfg|tunnel.cfg: not JSON"
                "missing_plan|${configs}/tunnel.cfg|/nonexistent.json|/nonexistent.json: cannot read the plan file"
                "negative_runs|${configs}/tunnel.cfg|--runs|-1|--runs: expected an integer >= 1, got '-1'"
                "zero_runs|${configs}/tunnel.cfg|--runs|0|--runs: expected an integer >= 1, got '0'"
                "replan_time|${configs}/tunnel.cfg|--replan-time|0|--replan-time"
                "stock_planner|${configs}/tunnel.cfg|--planner|geometric_rrtstar|plans with cirrtstar or cerrtstar"
                "option|${configs}/tunnel.cfg|--bogus|--bogus: unknown option"
                "video_speed|${configs}/tunnel.cfg|--video-speed|0|--video-speed"
                "boost_thrust|${configs}/tunnel.cfg|--boost-thrust|1.5|--boost-thrust"
                "missing_problem|/nonexistent.cfg|nonexistent.cfg")
        if(CIRRT_VIEWER)
            # a simulation's viewer: the plan and three perturbed runs' executed paths; the tunnel's walls drawn as
            # points first (as a map of more than 50 000 boxes would be), then switched to boxes
            add_test(NAME CirrtSimulate.HtmlViewerWithRuns
                COMMAND ${run_and_check} --remove ${out}/sim-view.html --exit 0,1 --output "tunnel: runs=3 "
                        --output "drawn, slider moves the vehicle, no console errors" --text ${out}/sim-view.html
                        -- $<TARGET_FILE:cirrt_simulate> ${configs}/tunnel.cfg --time 60 --iterations 1500 --runs 3
                        --perturb --html ${out}/sim-view.html --quiet
                        --and ${viewer_test} ${out}/sim-view.html --runs 3 --points-above 1 --switch-to-boxes)
            set_tests_properties(CirrtSimulate.HtmlViewerWithRuns PROPERTIES RESOURCE_LOCK chromium TIMEOUT 600)
        endif()
        # the first run filmed off screen (EGL, Mesa's software renderer; ffmpeg): the frames its duration gives,
        # none blank, the contact flashed (tests/cli/check_video.py, against the simulation's JSON)
        add_test(NAME CirrtSimulate.VideoOfCorridor3d
            COMMAND ${run_and_check} --remove ${out}/corridor3d.mp4 --remove ${out}/corridor3d-video.json
                    --exit 0,1 --output "video .*corridor3d.mp4: [0-9]+ frames of run seed=1"
                    --output "none blank, [1-9] contact\\(s\\) flashed" --json ${out}/corridor3d-video.json
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/corridor3d.cfg --time 60 --iterations 3000 --seed 1
                    --video ${out}/corridor3d.mp4 --json ${out}/corridor3d-video.json --quiet
                    --and /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/check_video.py ${out}/corridor3d.mp4
                    ${out}/corridor3d-video.json)
        set_tests_properties(CirrtSimulate.VideoOfCorridor3d PROPERTIES TIMEOUT 600 RESOURCE_LOCK chromium)
        if(CIRRT_SANITIZE)
            # Mesa's software driver leaks a few hundred bytes of its own and is unloaded at exit, before
            # LeakSanitizer could name it in a suppression ("<unknown module>"): leaks are not checked in this
            # test of the sanitizer build (addresses and undefined behaviour still are)
            set_property(TEST CirrtSimulate.VideoOfCorridor3d APPEND PROPERTY ENVIRONMENT
                "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
        endif()
        add_test(NAME CirrtSimulate.VideoToAMissingDirectoryExits2
            COMMAND ${run_and_check} --exit 2 --output "video: writeFlightVideo: cannot write ./nonexistent/dir/flight.mp4.: No such file"
                    --absent /nonexistent/dir/flight.mp4
                    -- $<TARGET_FILE:cirrt_simulate> ${configs}/tunnel.cfg --time 60 --iterations 1500
                    --video /nonexistent/dir/flight.mp4 --video-speed 20 --quiet)
        if(CIRRT_VIEWER)
            # bad plans exit 2 before any page is written
            cirrt_bad_input_tests(PREFIX CirrtSimulateHtml FILES ${out}/sim_bad.html
                COMMAND $<TARGET_FILE:cirrt_simulate> --html ${out}/sim_bad.html
                CASES
                    "plan_for_another_problem|${configs}/tunnel.cfg|${data}/gap_plan_stub.json|problem.name': the plan is for problem \"gap\", not 'tunnel'"
                    "not_a_plan|${configs}/tunnel.cfg|${data}/not_a_plan.json|key 'format': expected \"cirrt.trajectory.v1\""
                    "not_json|${configs}/tunnel.cfg|${configs}/tunnel.cfg|tunnel.cfg: not JSON")
        endif()
        add_test(NAME PlotSimulation.DrawsAndRefusesBadInput
            COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/cli/test_plot_simulation.py
                    ${PROJECT_SOURCE_DIR}/demos/plot_simulation.py $<TARGET_FILE:cirrt_plan> ${configs})
    endif()
    add_test(NAME PlotPlan.BadInputExits2
        COMMAND ${run_and_check} --exit 2 --remove ${out}/never.png --absent ${out}/never.png
                --output "nonexistent.json"
                -- /usr/bin/python3 ${PROJECT_SOURCE_DIR}/demos/plot_plan.py ${out}/never.png /nonexistent.json)
endif()

add_executable(cirrt_benchmark cirrt_benchmark.cpp benchmark/Options.cpp benchmark/RunPlan.cpp benchmark/Workers.cpp
    benchmark/Logs.cpp)
target_link_libraries(cirrt_benchmark PRIVATE cirrt::cirrt)
target_compile_options(cirrt_benchmark PRIVATE ${CIRRT_WARNINGS})
install(TARGETS cirrt_benchmark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(CIRRT_BUILD_TESTS)
    set(bench_dir ${CMAKE_CURRENT_BINARY_DIR}/benchmark_test)
    set(checks ${PROJECT_SOURCE_DIR}/tests/benchmark)
    # the OMPL version the log must name: the one find_package found (from its omplConfigVersion.cmake)
    if(NOT ompl_VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+")
        message(FATAL_ERROR "find_package(ompl) set no version (ompl_VERSION='${ompl_VERSION}')")
    endif()
    # A tiny config end to end: log, database, every planner, our run columns, progress rows; and Planner Arena's
    # loader on the database when `make test` has installed it (build/plannerarena), else skipped (exit 77).
    add_test(NAME CirrtBenchmark.TinyConfigToDatabase
        COMMAND ${run_and_check} --remove ${bench_dir}/full --text ${bench_dir}/full/tiny.log
                --sqlite ${bench_dir}/full/tiny.db --output "wrote .*tiny.log.*wrote .*tiny.db.*ok: 8 runs"
                -- $<TARGET_FILE:cirrt_benchmark> ${data}/tiny_benchmark.cfg --output ${bench_dir}/full --jobs 2
                   --db ${bench_dir}/full/tiny.db
                --and /usr/bin/python3 ${checks}/check_benchmark_db.py ${bench_dir}/full/tiny.db ${ompl_VERSION})
    set(plannerarena_python ${PROJECT_SOURCE_DIR}/build/plannerarena/bin/python)
    add_test(NAME PlannerArena.LoadsTheDatabase
        COMMAND sh -c "test -x \"$0\" || { echo 'no Planner Arena in build/plannerarena: make test installs it'; exit 77; }; exec \"$@\""
                ${plannerarena_python} ${run_and_check} --remove ${bench_dir}/arena --text ${bench_dir}/arena/tiny.log
                --sqlite ${bench_dir}/arena/tiny.db --output "plannerarena loaded 8 runs"
                -- $<TARGET_FILE:cirrt_benchmark> ${data}/tiny_benchmark.cfg --output ${bench_dir}/arena
                   --db ${bench_dir}/arena/tiny.db --jobs 2
                --and /usr/bin/python3 ${checks}/check_benchmark_db.py ${bench_dir}/arena/tiny.db ${ompl_VERSION}
                      ${plannerarena_python})
    set_tests_properties(PlannerArena.LoadsTheDatabase PROPERTIES SKIP_RETURN_CODE 77)
    # shards partition the runs: the union of 2 shards has the seeds of the unsharded run
    add_test(NAME CirrtBenchmark.ShardsPartitionTheRuns
        COMMAND ${run_and_check} --remove ${bench_dir}/shards --text ${bench_dir}/shards/full/tiny.log
                --text ${bench_dir}/shards/tiny.shard-0-of-2.log --text ${bench_dir}/shards/tiny.shard-1-of-2.log
                -- $<TARGET_FILE:cirrt_benchmark> ${data}/tiny_benchmark.cfg --output ${bench_dir}/shards/full --jobs 2
                --and $<TARGET_FILE:cirrt_benchmark> ${data}/tiny_benchmark.cfg --output ${bench_dir}/shards
                      --shard 0/2 --jobs 2
                --and $<TARGET_FILE:cirrt_benchmark> ${data}/tiny_benchmark.cfg --output ${bench_dir}/shards
                      --shard 1/2 --jobs 2
                --and /usr/bin/python3 ${checks}/check_shards.py ${bench_dir}/shards/full/tiny.log
                      ${bench_dir}/shards/tiny.shard-0-of-2.log ${bench_dir}/shards/tiny.shard-1-of-2.log)
    # a killed run is a crash in the log (and the database still builds); SIGINT stops everything, cleanly
    add_test(NAME CirrtBenchmark.KilledRunsAndInterruptions
        COMMAND ${run_and_check}
                -- /usr/bin/python3 ${checks}/check_interruptions.py $<TARGET_FILE:cirrt_benchmark>
                   ${data}/ci_only_benchmark.cfg ${bench_dir}/interruptions)
    # a shard without runs of a config writes no log and is no error
    add_test(NAME CirrtBenchmark.EmptyShard
        COMMAND ${run_and_check} --remove ${bench_dir}/empty --output "no runs in shard 5/10"
                --absent ${bench_dir}/empty/tiny.log
                -- $<TARGET_FILE:cirrt_benchmark> ${data}/ci_only_benchmark.cfg --runs 1 --shard 5/10
                   --output ${bench_dir}/empty)
    # the scratch directory (in TMPDIR) is gone after a run, after a bad config and after a bad option
    add_test(NAME CirrtBenchmark.LeavesNoScratchDirectory
        COMMAND ${run_and_check} --exit 0,2 --remove ${bench_dir}/tmp --remove ${bench_dir}/scratch
                --output "planner 'rrtconnect': unknown planner" --output "both are problem 'tiny'"
                -- /bin/mkdir -p ${bench_dir}/tmp
                --and /usr/bin/env TMPDIR=${bench_dir}/tmp $<TARGET_FILE:cirrt_benchmark> ${data}/ci_only_benchmark.cfg
                      --runs 1 --time 0.05 --output ${bench_dir}/scratch
                --and /usr/bin/env TMPDIR=${bench_dir}/tmp $<TARGET_FILE:cirrt_benchmark> ${data}/bad_bench_planner.cfg
                      --output ${bench_dir}/scratch
                --and /usr/bin/env TMPDIR=${bench_dir}/tmp $<TARGET_FILE:cirrt_benchmark> ${data}/tiny_benchmark.cfg
                      ${data}/ci_only_benchmark.cfg --output ${bench_dir}/scratch
                --and /bin/sh -c "test -z \"$(ls -A \"$0\")\"" ${bench_dir}/tmp)
    # bad configs and options: exit status 2, the message naming the file, line and key
    cirrt_bad_input_tests(PREFIX CirrtBenchmark FILES ${bench_dir}/bad/tiny.log
        COMMAND $<TARGET_FILE:cirrt_benchmark> --output ${bench_dir}/bad
        CASES
            "section|${data}/bad_bench_section.cfg|line 9: unknown section"
            "planner|${data}/bad_bench_planner.cfg|line 10: planner 'rrtconnect': unknown planner"
            "ambiguous|${data}/bad_bench_ambiguous.cfg|line 10: planner 'rrt': ambiguous planner name 'rrt': one of geometric_rrt, control_rrt"
            "parameter|${data}/bad_bench_parameter.cfg|line 11: planner 'control_sst': parameter 'selection_radiuss'"
            "value|${data}/bad_bench_value.cfg|line 10: key 'time_limit' in .benchmark.: expected a number, got 'fast'"
            "world|${data}/bad_bench_world.cfg|line 2: key 'world'.*no_such_world.yaml"
            "shard|${data}/tiny_benchmark.cfg|--shard|2/2|--shard: expected 0 <= I < N"
            "runs|${data}/tiny_benchmark.cfg|--runs|0|--runs"
            "jobs|${data}/tiny_benchmark.cfg|--jobs|100000|--jobs: expected an integer in \\[1, 256\\], got '100000'"
            "no_config|--jobs|2|no config file"
            "duplicate_names|${data}/bad_bench_duplicate.cfg|lines 10 and 11: two planners named 'CIRRTstar'"
            "two_configs_one_name|${data}/tiny_benchmark.cfg|${data}/ci_only_benchmark.cfg|both are problem 'tiny'"
            "unwritable_output|${data}/ci_only_benchmark.cfg|--output|/proc/cirrt|cannot create or write")
endif()
