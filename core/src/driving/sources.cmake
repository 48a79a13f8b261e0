# Driving models shared by the plugins (IDM, highway-env's lane follower, kinematic bicycle).
list(APPEND MTHRL_DRIVING_SOURCES src/driving/math.cpp src/driving/idm.cpp
     src/driving/lane_follower.cpp src/driving/bicycle.cpp)
