(define (problem d1) (:domain disj) (:init (p)) (:goal (r)))
