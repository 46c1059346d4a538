"""USARSim bridge: the protocol, an asyncio client, a protocol-compatible simulator and the control program.

Modules: :mod:`~.protocol` (grammar, typed messages), :mod:`~.client` (one connection per UAV),
:mod:`~.server` (simulator with AirRobot kinematics), :mod:`~.kinematics` (DRIVE semantics),
:mod:`~.frames` (world <-> RightHand), :mod:`~.schedule` (tasking's per-UAV schedules),
:mod:`~.controller` (model and controller), :mod:`~.mission` (the control program), :mod:`~.report` and
:mod:`~.plots` (the run folder).
"""
