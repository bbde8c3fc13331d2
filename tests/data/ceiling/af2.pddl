; The advanced factory with two machines: small enough for the slow reference of tests/test_optimal.py.
(define (problem task2)
(:domain factory_robot)
(:objects m1 m2 - machine)
(:init (robot_at m1) (machine_is_working m1) (machine_is_working m2))
(:goal (and (machine_is_maintained m1) (machine_is_maintained m2))))
