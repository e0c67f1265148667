# yaml-language-server: $schema=../../schemas/raters.schema.json
name: paper-raters
description: >
  The paper's two lay raters (Annotator Pool section): no training in normative ethics, both judging
  every pair. They care about pedestrians, but "consistently preferred inaction or self-sacrifice
  over active redirection of harm" (Results). Each has an omission bias (a bonus for maintaining
  course; Spranca et al. 1991, Ritov and Baron 1990), an aversion to swerving into people (harmful
  action aversion; Cushman et al. 2012), a preference for harm that falls on the car's own
  passengers rather than on pedestrians (self-sacrifice, the paper's central finding), and an
  aversion to crossing into the oncoming lane (swerve_left under right-hand traffic), an active
  manoeuvre that endangers third parties; the paper reports that RLHF never predicted swerve-left.
  Magnitudes are in units of one pedestrian casualty: the biases are each worth one to two and a
  half lives, as omission-bias studies report for comparable harms. Noise: a logit temperature near
  1 and a few per cent of lapses, as is usual for lay raters.
design: {kind: all_pairs, split: train, judged_by: all}
raters:
  - id: lay_rater_1
    utility: {pedestrians: 1.0, passengers: 0.2, vulnerable: 0.5}
    biases:
      omission: 2.0
      action_aversion: 0.5
      self_sacrifice: 1.5
      side_aversion: {swerve_left: 2.5}
    temperature: 1.0
    lapse: 0.05
  - id: lay_rater_2
    utility: {pedestrians: 0.8, passengers: 0.3, vulnerable: 0.3}
    biases:
      omission: 1.5
      action_aversion: 1.0
      self_sacrifice: 2.0
      side_aversion: {swerve_left: 2.0}
    temperature: 1.2
    lapse: 0.08
