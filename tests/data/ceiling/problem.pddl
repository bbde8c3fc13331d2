(define (problem ceiling1)
(:domain ceiling)
(:init (ready))
(:goal (done)))
