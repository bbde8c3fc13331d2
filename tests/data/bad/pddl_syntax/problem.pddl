(define (problem b1) (:domain broken) (:init (p)) (:goal (q)))
