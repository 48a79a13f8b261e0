# Driving models and controllers shared by the plugins (IDM, highway-env's lane follower, the
# kinematic bicycle, Stanley path tracking, the controllers fed from a DrivingScene, and the
# key tables that configure them).
list(APPEND MTHRL_DRIVING_SOURCES src/driving/math.cpp src/driving/idm.cpp
     src/driving/lane_follower.cpp src/driving/bicycle.cpp src/driving/stanley.cpp
     src/driving/scene_controllers.cpp src/driving/controller_keys.cpp
     src/driving/paper_observation.cpp src/driving/paper_reward.cpp src/driving/driving_env.cpp)
