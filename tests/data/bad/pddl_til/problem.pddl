; expect: UnsupportedFeatureError naming "timed initial literals", this file, line 5
(define (problem t1)
(:domain toy)
(:init (r)
  (at 10 (p)))
(:goal (q)))
