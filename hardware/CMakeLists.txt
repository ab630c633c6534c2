# vsa::hardware — wire protocol, transports, bench loop, virtual rig, logging (issue 5).
