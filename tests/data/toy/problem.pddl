(define (problem toy1)
(:domain toy)
(:init (r))
(:goal (and (s) (q))))
