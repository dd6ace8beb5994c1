# gwdebug bench: replan timing and its option errors.
gw_cli_test(bench_small_model 0 "replan total" bench --model ${SMALL_WEIGHTS} --repeat 3 --warmup 1
            ${BUILTIN}/urban_stop_and_go.gwscene.json)
gw_cli_test(bench_settings 0 "strategy=nearest tau=20 K=5 graph=full static=ignore min_score=0.3 .*S=3 solver=heun.* excluded=2,3"
            bench --model ${SMALL_WEIGHTS} --repeat 2 --k 5 --radius 20 --steps 3 --solver heun --strategy nearest
            --graph full --exclude 2,3 --ignore-static --min-score 0.3
            ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_scene_as_weights 1 "highway_merge.gwscene.json: header: header length" bench
            --model ${BUILTIN}/highway_merge.gwscene.json ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_min_score_out_of_range 2 "^error: --min-score: Value 1.5 not in range 0.000000 to 1.000000"
            bench --model ${SMALL_WEIGHTS} --min-score 1.5 ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_bad_solver 2 "--solver" bench --model ${SMALL_WEIGHTS} --solver rk4 ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_frame_out_of_range 2 "--frame: 99 is past the last frame" bench --model ${SMALL_WEIGHTS} --frame 99
            ${BUILTIN}/highway_merge.gwscene.json)
# bench --score: the driving score of frames; its errors.
gw_cli_test(bench_score 0 "median over frames [0-9.]+ ms, slowest frame [0-9.]+ ms"
            bench --score ${BUILTIN}/pedestrian_crossing.gwscene.json --frame 10 --repeat 2)
gw_cli_test(bench_score_with_model 2 "^error: bench: --score times the driving score alone: no --model or --planner"
            bench --score --model ${SMALL_WEIGHTS} ${BUILTIN}/highway_merge.gwscene.json)
gw_cli_test(bench_score_frame_past_the_end 2 "^error: --frame: 99 is past the last frame"
            bench --score --frame 99 ${BUILTIN}/highway_merge.gwscene.json)
