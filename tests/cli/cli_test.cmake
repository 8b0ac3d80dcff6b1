# Runs the dustsim command line and checks exit codes and output.
# Invoked by CTest with -DDUSTSIM=<path to the executable>.

function(run_dustsim expected_rc must_contain)
  execute_process(COMMAND ${DUSTSIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "dustsim ${ARGN}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif()
  string(FIND "${out}${err}" "${must_contain}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "dustsim ${ARGN}: output lacks '${must_contain}'\n${out}\n${err}")
  endif()
  set(LAST_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

function(json_number json key)
  string(JSON value GET "${json}" ${key})
  set(VALUE ${value} PARENT_SCOPE)
endfunction()

# material --json: the derived constants of docs/model.md.
run_dustsim(0 "equilibrium_overlap" material --json)
string(JSON d GET "${LAST_OUTPUT}" equilibrium_overlap)
string(JSON f GET "${LAST_OUTPUT}" adhesion_force)
string(JSON vp LENGTH "${LAST_OUTPUT}" v_plast)
foreach(k reduced_modulus shear_modulus rolling_energy grain_mass)
  string(JSON ignored GET "${LAST_OUTPUT}" ${k})
endforeach()
if(vp LESS 2)
  message(FATAL_ERROR "v_plast should list two values")
endif()
# CMake has no floating point; compare via scaled strings with math on integers.
math(EXPR ok_d "0")
if(d MATCHES "^2\\.9[89]|^3\\.0[0-4]")
  set(ok_d 1)
endif()
if(NOT ok_d OR NOT d MATCHES "e-10$")
  message(FATAL_ERROR "equilibrium_overlap ${d} not within 1 % of 3.011e-10")
endif()
if(NOT f MATCHES "^1\\.18.*e-07$|^1\\.19.*e-07$|^1\\.20.*e-07$")
  message(FATAL_ERROR "adhesion_force ${f} not within 1 % of 1.194e-7")
endif()

# pair --json: restitution in [0.66, 0.71].
run_dustsim(0 "restitution" pair --v 1 --no-adhesion --json)
string(JSON e GET "${LAST_OUTPUT}" restitution)
string(JSON stuck GET "${LAST_OUTPUT}" stuck)
foreach(k contact_time max_overlap)
  string(JSON ignored GET "${LAST_OUTPUT}" ${k})
endforeach()
if(NOT e MATCHES "^0\\.6[6-9]|^0\\.70")
  message(FATAL_ERROR "restitution ${e} not in [0.66, 0.71)")
endif()
if(NOT stuck STREQUAL "OFF" AND NOT stuck STREQUAL "false")
  message(FATAL_ERROR "stuck = ${stuck}")
endif()
run_dustsim(0 "\"stuck\": true" pair --v 0.05 --json)

# vfrag --json: keys and definition.
run_dustsim(0 "smallest relative speed" vfrag --json --tolerance 1e-3)
foreach(k v_frag_relative v_frag_per_grain e_break)
  string(JSON ignored GET "${LAST_OUTPUT}" ${k})
endforeach()
# With no flags, the reference as run (docs/model.md, "The reference as run"):
# its measured 0.17 m/s within 0.005 (this law: 0.1717); the printed reading
# one flag away: 0.3100 m/s.
string(JSON vf GET "${LAST_OUTPUT}" v_frag_relative)
if(NOT vf MATCHES "^0\\.1(7[0-4]|6[5-9])")
  message(FATAL_ERROR "vfrag with the defaults: ${vf} m/s, expected 0.17 +- 0.005")
endif()
run_dustsim(0 "smallest relative speed" vfrag --preset silica-printed --json --tolerance 1e-3)
string(JSON vf GET "${LAST_OUTPUT}" v_frag_relative)
if(NOT vf MATCHES "^0\\.31[01]")
  message(FATAL_ERROR "vfrag --preset silica-printed: ${vf} m/s, expected 0.3100")
endif()

# The ice preset (docs/model.md, "Materials"): its material, its own time step, e = 0.69.
run_dustsim(0 "\"preset\": \"ice\"" material --preset ice --json)
string(JSON dt GET "${LAST_OUTPUT}" model time_step)
string(JSON f GET "${LAST_OUTPUT}" adhesion_force)
string(JSON e GET "${LAST_OUTPUT}" restitution_1ms)
# CMake's JSON reader writes doubles with 17 digits: 5e-12 reads 4.9999999999999997e-12.
set(five_ps "^(5e-12|4\\.99999999999999[0-9]*e-12)$")
if(NOT dt MATCHES "${five_ps}")
  message(FATAL_ERROR "ice preset: model.time_step ${dt}, expected 5e-12")
endif()
if(NOT f MATCHES "^6\\.28[0-9]*e-08$")
  message(FATAL_ERROR "ice adhesion_force ${f} not 6.28e-8 N")
endif()
if(NOT e MATCHES "^0\\.6[89]")
  message(FATAL_ERROR "ice restitution_1ms ${e} not in [0.68, 0.70)")
endif()
# Under the jkr-dt law `material` measures the restitution with JKR adhesion
# (the law cannot run without it) and reports the law's own constants:
# silica-printed's (gamma = 0.05) pull-off force 3 pi gamma R_red = 1.791e-7 N,
# e(1 m/s) = 0.360 (docs/model.md, "The jkr-dt law", "Measured").
run_dustsim(0 "pull-off force F_c" material --set model.contact=jkr-dt)
run_dustsim(0 "\"restitution_1ms_with_adhesion\": true" material --preset silica-printed --set model.contact=jkr-dt --json)
string(JSON fc GET "${LAST_OUTPUT}" jkr pull_off_force)
string(JSON e GET "${LAST_OUTPUT}" restitution_1ms)
if(NOT fc MATCHES "^1\\.79[0-9]*e-07$" OR NOT e MATCHES "^0\\.36")
  message(FATAL_ERROR "material under jkr-dt: F_c ${fc}, e(1 m/s) ${e}; expected 1.79e-7 N, 0.36")
endif()
run_dustsim(0 "two ice grains" pair --preset ice --v 10 --no-adhesion)
run_dustsim(0 "stuck" pair --preset ice --v 1)
# docs/model.md: v_frag = 9.0895 m/s relative for ice at 5 ps.
run_dustsim(0 "smallest relative speed" vfrag --preset ice --json --tolerance 1e-3)
string(JSON vf GET "${LAST_OUTPUT}" v_frag_relative)
if(NOT vf MATCHES "^9\\.0[89]")
  message(FATAL_ERROR "ice v_frag_relative ${vf} not in [9.08, 9.10)")
endif()
# A preset on the command line replaces the material and time step a file spells
# out (examples/config.toml: silica's).
run_dustsim(0 "\"preset\": \"ice\"" material --config ${SOURCE}/examples/config.toml --preset ice --json)
string(JSON r GET "${LAST_OUTPUT}" material grain_radius)
string(JSON dt GET "${LAST_OUTPUT}" model time_step)
if(NOT r MATCHES "^(1e-07|9\\.99999999999999[0-9]*e-08)$" OR NOT dt MATCHES "${five_ps}")
  message(FATAL_ERROR "--config examples/config.toml --preset ice: grain_radius ${r}, time_step ${dt}")
endif()

# Help and bad input: clear message, non-zero exit.
run_dustsim(0 "--no-adhesion" pair --help)
run_dustsim(0 "--json" material --help)
run_dustsim(2 "material.poisson_ratio = 0.6: must be in [0, 0.5)" material --set material.poisson_ratio=0.6)
run_dustsim(2 "did you mean material.density" material --set material.densty=2000)
run_dustsim(2 "b = " pair --v 1 --b 2e-6)
run_dustsim(2 "v = -1" pair --v -1)
run_dustsim(2 "config file" material --config no-such-file.toml)
run_dustsim(106 "required" pair)

# grow, collide, analyze: JSON keys, files, exit codes.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run_dustsim(0 "filling_factor_global" grow --n 300 --phi 0.17 --seed 2 --out ${WORK}/a.grains --json)
foreach(k n radius radius_of_gyration filling_factor filling_factor_global contacts seed)
  string(JSON ignored GET "${LAST_OUTPUT}" ${k})
endforeach()
run_dustsim(0 "filling factor" grow --in ${WORK}/a.grains)
# grow --kind: the aggregate families (docs/collision.md, "Aggregate families").
foreach(kind bpca bcca bam1 bam2)
  run_dustsim(0 "fractal_dimension" grow --kind ${kind} --n 1024 --seed 1 --json)
  foreach(k n cluster_kind radius_of_gyration characteristic_radius filling_factor_characteristic filling_factor
          fractal_dimension fractal_fit contacts contact_histogram grains_with_2_contacts grains_with_3_contacts)
    string(JSON ignored GET "${LAST_OUTPUT}" ${k})
  endforeach()
endforeach()
run_dustsim(0 "\"cluster_kind\": \"compact\"" grow --kind compact --n 150 --phi 0.25 --json --out ${WORK}/c.grains)
run_dustsim(2 "collision.cluster_kind = \"dla\": must be \"random\", \"bpca\"" grow --kind dla --n 10)
run_dustsim(2 "collision.grains = 1000: BCCA" grow --kind bcca --n 1000)
run_dustsim(0 "\"outcome\"" collide --set n=60 --set phi=0.15 --set t_end=1e-7 --set run.stop_when_settled=false --set box=2e-4 --out ${WORK}/run --json)
foreach(k n1 n2 n_s x outcome filling_factor fragment_sizes contacts wall_seconds grain_steps_per_second config seeds code)
  string(JSON ignored GET "${LAST_OUTPUT}" ${k})
endforeach()
foreach(f results.json timeseries.csv final.grains initial.grains final.png final-filling.png initial.png)
  if(NOT EXISTS ${WORK}/run/${f})
    message(FATAL_ERROR "collide did not write ${f}")
  endif()
endforeach()
run_dustsim(0 "\"n1\"" analyze ${WORK}/run/final.grains --json --out ${WORK}/analysis)
if(NOT EXISTS ${WORK}/analysis/analysis.json OR NOT EXISTS ${WORK}/analysis/filling.png)
  message(FATAL_ERROR "analyze --out did not write analysis.json and filling.png")
endif()
# Ice end to end: a cluster of ice grains (R = 28 um x (R_g / 0.76 um) x (N / 7200)^(1/3)),
# then a collision of two at 5 m/s at the preset's time step that sticks and settles
# (docs/model.md, "Materials": 0.7 us, 140,000 steps, one fragment of 120 grains).
run_dustsim(0 "\"preset\": \"ice\"" grow --preset ice --n 300 --phi 0.17 --seed 2 --json)
string(JSON r GET "${LAST_OUTPUT}" material grain_radius)
string(JSON rc GET "${LAST_OUTPUT}" cluster_radius)
if(NOT r MATCHES "^(1e-07|9\\.99999999999999[0-9]*e-08)$" OR NOT rc MATCHES "^1\\.27[0-9]*e-06$")
  message(FATAL_ERROR "grow --preset ice: grain_radius ${r}, cluster_radius ${rc} (expected 1e-7, 1.277e-6)")
endif()
run_dustsim(0 "\"outcome\"" collide --preset ice --set n=60 --set phi=0.156 --set t_end=2e-6 --set run.settle_window=5e-7
            --set box=2e-5 --set output.pictures=false --out ${WORK}/run-ice --json)
string(JSON dt GET "${LAST_OUTPUT}" config model time_step)
string(JSON outcome GET "${LAST_OUTPUT}" outcome)
string(JSON settled GET "${LAST_OUTPUT}" settled)
string(JSON n1 GET "${LAST_OUTPUT}" n1)
if(NOT dt MATCHES "${five_ps}" OR NOT outcome STREQUAL "sticking" OR NOT settled OR NOT n1 EQUAL 120)
  message(FATAL_ERROR "ice collision: time_step ${dt}, ${outcome}, settled ${settled}, N1 = ${n1}; "
                      "expected 5e-12, sticking, settled, 120")
endif()
# Clusters of another kind, grown by the set-up.
run_dustsim(0 "outcome" collide --set collision.cluster_kind=bam2 --set n=64 --set t_end=5e-8 --set run.stop_when_settled=false --set box=2e-4
            --set output.pictures=false --out ${WORK}/run-bam2)
# Unequal partners (docs/collision.md, "Unequal partners"): 600 grains against 100, and their growth.
run_dustsim(0 "partners 600 + 100 grains" collide --set n=600 --set n_b=100 --set phi=0.16 --set t_end=5e-8
            --set run.stop_when_settled=false --set box=2e-4 --set output.pictures=false --out ${WORK}/run-unequal)
file(READ ${WORK}/run-unequal/results.json unequal)
foreach(k grains larger smaller largest_over_larger growth_efficiency transfer_grains transfer_fraction)
  string(JSON ignored GET "${unequal}" partners ${k})
endforeach()
string(JSON n_b GET "${unequal}" clusters 1 n)
if(NOT n_b EQUAL 100)
  message(FATAL_ERROR "cluster b has ${n_b} grains, expected 100")
endif()
# An open box too small for the partners is enlarged (docs/collision.md, "Room to collide").
run_dustsim(0 "\"enlarged\": true" collide --set boundary=open --set box=1e-5 --set n=60 --set phi=0.15 --set t_end=5e-8
            --set run.stop_when_settled=false --set output.pictures=false --out ${WORK}/run-open-enlarged --json)
# Clusters from files.
run_dustsim(0 "outcome" collide --set collision.cluster_a=\"${WORK}/a.grains\" --set collision.cluster_b=\"${WORK}/a.grains\"
            --set t_end=5e-8 --set run.stop_when_settled=false --set box=2e-4 --set output.pictures=false --out ${WORK}/run-files)

run_dustsim(2 "collision.speed = -1: must be > 0" collide --set v=-1 --out ${WORK}/bad)
run_dustsim(2 "collision.impact_parameter = 2.5: must be in [0, 2)" collide --set b=2.5 --out ${WORK}/bad)
run_dustsim(2 "did you mean collision.speed" collide --set collision.sped=3 --out ${WORK}/bad)
run_dustsim(2 "collision.box" collide --set box=1e-6 --set n=50 --set phi=0.15 --out ${WORK}/bad)
run_dustsim(2 "cannot be opened" analyze ${WORK}/missing.grains)
file(WRITE ${WORK}/broken.grains "# dustsim-grains 1\n# {\"kind\":\"state\",\"n\":3,\"density\":2000,\"box\":1e-4}\n# columns: id origin radius x y z vx vy vz wx wy wz\n0 0 7.6e-7 0 0 0 0 0 0 0 0 0\n")
run_dustsim(2 "truncated" analyze ${WORK}/broken.grains)
run_dustsim(2 "filling_factor = 0.9: must be in (0, 0.74)" grow --n 100 --phi 0.9)
